<?xml version="1.0"?>
<robot name="t" xmlns:x="http://www.ros.org/wiki/xacro" xmlns:xacro="urn:other">
<x:property name="a" value="1"/>
<xacro:property name="b" value="2"/>
<link name="${b}"/>
</robot>
