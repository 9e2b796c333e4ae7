<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="p" value="fw"/>
<xacro:macro name="m" params="p:=^ q:=^|dflt">
<link name="${p}" q="${q}"/>
</xacro:macro>
<xacro:m/>
</robot>
