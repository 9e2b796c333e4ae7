<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="n" value="3"/>
<xacro:if value="${n == 3}"><link name="eq"/></xacro:if>
<xacro:if value="${n}"><link name="int"/></xacro:if>
<xacro:if value="${0.0}"><link name="zero"/></xacro:if>
</robot>
