<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:if value="true"><link name="a"/></xacro:if>
<xacro:if value="false"><link name="b"/></xacro:if>
<xacro:unless value="false"><link name="c"/></xacro:unless>
<xacro:unless value="1"><link name="d"/></xacro:unless>
</robot>
