<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="a" value="2"/>
<link name="x" v="${'big' if a > 1 else 'small'}" w="${a in [1,2]}"/>
</robot>
