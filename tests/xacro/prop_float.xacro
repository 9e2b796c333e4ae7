<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="a" value="1.0"/>
<link name="x" v="${a}" w="${a*3}" z="${1/3}" e="${1e-5}" big="${1e16}"/>
</robot>
