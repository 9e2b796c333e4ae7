<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="a" value="out"/>
<xacro:macro name="m">
<xacro:property name="a" value="in"/>
<link name="${a}"/>
</xacro:macro>
<xacro:m/>
<link name="${a}"/>
</robot>
