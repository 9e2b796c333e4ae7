<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:if value="false"><xacro:include filename="inc/missing.xacro"/></xacro:if>
<link name="x"/>
</robot>
