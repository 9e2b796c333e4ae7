<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="inner">
<xacro:property name="p" value="in" scope="parent"/>
</xacro:macro>
<xacro:macro name="outer">
<xacro:inner/>
<link name="${p}"/>
</xacro:macro>
<xacro:outer/>
</robot>
