<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:include filename="inc/outer_ns.xacro" ns="a"/>
<xacro:a.b.part n="nested"/>
<link name="${a.b.part_prop}"/>
</robot>
