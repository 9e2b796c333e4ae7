<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<!-- keep me -->

<!-- drop me -->
<xacro:property name="a" value="1"/>
<link name="x"/>
</robot>
