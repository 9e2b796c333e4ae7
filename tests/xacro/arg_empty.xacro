<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:arg name="a" default=""/>
<link name="x$(arg a)y"/>
</robot>
