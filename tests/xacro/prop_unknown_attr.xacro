<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="a" value="1" foo="bar"/>
<link name="x${a}"/>
</robot>
