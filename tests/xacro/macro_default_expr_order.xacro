<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="d" value="D"/>
<xacro:macro name="m" params="a:=${d} b:=$(arg x)">
<link name="${a}" b="${b}"/>
</xacro:macro>
<xacro:arg name="x" default="X"/>
<xacro:m/>
</robot>
