<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m" params="v:=0">
<xacro:property name="w" default="${v+1}"/>
<link name="l${w}"/>
</xacro:macro>
<xacro:m/>
<xacro:m v="5"/>
</robot>
