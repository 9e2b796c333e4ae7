<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="outer" value="O"/>
<xacro:include filename="inc/uses_outer.xacro" ns="u"/>
<link name="${u.derived}"/>
</robot>
