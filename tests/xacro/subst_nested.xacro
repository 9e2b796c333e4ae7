<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="p" value="a"/>
<xacro:arg name="a" default="AV"/>
<link name="$(arg ${p})" v="${'$(arg a)'.lower()}"/>
</robot>
