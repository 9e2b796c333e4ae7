<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="p" value="in" scope="parent"/>
<link name="x"/>
</robot>
