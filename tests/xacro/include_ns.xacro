<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:include filename="inc/part.xacro" ns="ns1"/>
<xacro:ns1.part n="q"/>
<link name="${ns1.part_prop}"/>
</robot>
