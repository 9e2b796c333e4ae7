<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<!-- dropped -->
<xacro:property name="a" value="1"/>
<!-- kept -->

<xacro:property name="b" value="2"/>
<!-- c1 -->
<!-- c2 -->
<xacro:if value="1"><link name="x"/></xacro:if>
<!-- plain ${a} -->
<link name="y"/>
</robot>
