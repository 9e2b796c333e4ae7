<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="a" value="1"/>
<xacro:property name="a" remove="true"/>
<xacro:property name="a" default="7"/>
<link name="x" v="${a}"/>
</robot>
