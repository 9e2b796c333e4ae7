<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<link name="x">
<xacro:attribute name="type" value="${1+1}"/>
<xacro:attribute name="name" value="over"/>
</link>
</robot>
