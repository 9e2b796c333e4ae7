<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:include filename="inc/two_macros.xacro" ns="t"/>
<xacro:t.first v="1"/>
</robot>
