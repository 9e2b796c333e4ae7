<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="b" value="${a*2}"/>
<xacro:property name="a" value="3"/>
<link name="x" v="${b}"/>
</robot>
