<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="a" value="1"/>
<xacro:property name="a" default="2"/>
<xacro:property name="b" default="3"/>
<link name="x" v="${a} ${b}"/>
</robot>
