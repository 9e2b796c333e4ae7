<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:include filename="inc/part.xacro" ns="p"/>
<link name="x" v="${p.pi}"/>
</robot>
