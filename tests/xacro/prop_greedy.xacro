<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="a" value="3"/>
<xacro:property name="b" value="${a*2}" lazy_eval="false"/>
<xacro:property name="a" value="5"/>
<link name="x" v="${b}" a="${a}"/>
</robot>
