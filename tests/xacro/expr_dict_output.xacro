<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="d" value="${dict(a=1, b='x')}"/>
<link name="x" v="${d}" t="${(1, 2)}" n="${None}" l="${['a', 1.5]}"/>
</robot>
