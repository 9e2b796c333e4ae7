<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="pi" value="3"/>
<link name="x" v="${pi}"/>
</robot>
