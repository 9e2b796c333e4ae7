<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:arg name="n" default="3"/>
<link name="x" v="${$(arg n) * 2}" w="${xacro.arg('n')}"/>
</robot>
