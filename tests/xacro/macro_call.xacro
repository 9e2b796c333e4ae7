<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m1" params="v">
<link name="one${v}"/>
</xacro:macro>
<xacro:property name="which" value="m1"/>
<xacro:call macro="${which}" v="x"/>
</robot>
