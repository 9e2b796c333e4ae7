<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="a" value="true"/>
<xacro:property name="b" value="False"/>
<link name="x" v="${a} ${b} ${a and b}"/>
</robot>
