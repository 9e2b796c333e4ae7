<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<link name="x"><xacro:if value="1">inline</xacro:if></link>
<link name="y">a<xacro:if value="1">b</xacro:if></link>
</robot>
