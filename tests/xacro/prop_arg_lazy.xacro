<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="p" value="$(arg a)_x"/>
<xacro:arg name="a" default="late"/>
<link name="${p}"/>
</robot>
