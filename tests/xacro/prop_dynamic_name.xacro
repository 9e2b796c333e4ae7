<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="n" value="foo"/>
<xacro:property name="${n}_x" value="5"/>
<link name="x" v="${foo_x}"/>
</robot>
