<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="d" value="${xacro.dotify(dict(a=1))}"/>
<link name="x" v="${d.a}"/>
</robot>
