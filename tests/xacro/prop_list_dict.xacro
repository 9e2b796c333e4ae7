<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="l" value="${[1,2,3]}"/>
<xacro:property name="d" value="${dict(a=1, b=2)}"/>
<link name="x" v="${l}" w="${d}" s="${l[1:]}" k="${d['b']}"/>
</robot>
