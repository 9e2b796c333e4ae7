<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m">
<link name="${v}"/>
</xacro:macro>
<xacro:macro name="caller" params="v">
<xacro:m/>
</xacro:macro>
<xacro:caller v="dyn"/>
</robot>
