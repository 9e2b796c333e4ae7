<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:arg name="a" default="A"/>
<xacro:arg name="b" default="$(arg a)B"/>
<link name="$(arg b)"/>
</robot>
