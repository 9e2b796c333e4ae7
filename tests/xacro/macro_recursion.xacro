<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="loop" params="n">
<xacro:if value="${n > 0}">
<link name="l${n}"/>
<xacro:loop n="${n-1}"/>
</xacro:if>
</xacro:macro>
<xacro:loop n="4"/>
</robot>
