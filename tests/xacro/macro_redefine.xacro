<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m"><link name="first"/></xacro:macro>
<xacro:macro name="m"><link name="second"/></xacro:macro>
<xacro:m/>
</robot>
