<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="a" value="${b}"/>
<xacro:property name="b" value="${a}"/>
<link name="${a}"/>
</robot>
