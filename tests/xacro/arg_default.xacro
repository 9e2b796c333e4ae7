<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:arg name="a" default="dflt"/>
<link name="$(arg a)"/>
</robot>
