<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="xacro:m"><link name="x"/></xacro:macro>
<xacro:m/>
</robot>
