<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m">
<xacro:property name="g" value="42" scope="global"/>
</xacro:macro>
<xacro:m/>
<link name="x" v="${g}"/>
</robot>
