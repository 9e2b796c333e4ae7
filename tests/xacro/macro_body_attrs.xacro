<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m" params="a:=${1+1}">
<link name="${a}"/>
</xacro:macro>
<xacro:m/>
</robot>
