<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="x" value="global"/>
<xacro:macro name="m" params="x y">
<link name="${x}" y="${y}"/>
</xacro:macro>
<xacro:macro name="c" params="x">
<xacro:m x="${x}_2" y="${x}"/>
</xacro:macro>
<xacro:c x="local"/>
</robot>
