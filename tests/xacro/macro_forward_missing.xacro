<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m" params="zz:=^">
<link name="${zz}"/>
</xacro:macro>
<xacro:m/>
</robot>
