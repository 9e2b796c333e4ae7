<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="zz" remove="true"/>
<link name="x"/>
</robot>
