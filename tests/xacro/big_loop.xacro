<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="loop" params="n">
<xacro:if value="${n}">
<link name="l${n}"/>
<joint name="j${n}" type="fixed"><parent link="l${n}"/><child link="l${n-1}"/></joint>
<xacro:loop n="${n-1}"/>
</xacro:if>
</xacro:macro>
<link name="l0"/>
<xacro:loop n="60"/>
</robot>
