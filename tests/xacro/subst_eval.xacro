<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:arg name="n" default="2"/>
<link name="$(eval 1 + n * 2)" s="$(eval 'a' + 'b')"/>
</robot>
