<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="f" value="${lambda x: x*2}"/>
<link name="x" v="${f(21)}"/>
</robot>
