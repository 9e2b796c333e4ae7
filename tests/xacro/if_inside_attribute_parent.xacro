<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<link name="x">
<xacro:if value="1"><xacro:attribute name="type" value="from_if"/></xacro:if>
</link>
</robot>
