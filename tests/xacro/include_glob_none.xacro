<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:include filename="inc/glob/*.nomatch"/>
<link name="x"/>
</robot>
