<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<link name="a"> <xacro:property name="p" value="1"/>x</link>
<link name="b"><!--c--><xacro:property name="q" value="1"/>y</link>
<link name="c">
<xacro:property name="r" value="1"/>
</link>
</robot>
