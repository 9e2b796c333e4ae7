<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m"><!-- in body --><link name="x"/></xacro:macro>
<!-- before call -->
<xacro:m/>
<!-- after -->
</robot>
