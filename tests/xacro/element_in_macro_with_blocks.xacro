<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="tag" params="t *body">
<xacro:element xacro:name="${t}"><xacro:insert_block name="body"/></xacro:element>
</xacro:macro>
<xacro:tag t="gazebo"><plugin name="p"/></xacro:tag>
</robot>
