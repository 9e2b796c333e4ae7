<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="outer_m"><link name="om"/></xacro:macro>
<xacro:include filename="inc/calls_outer.xacro" ns="n"/>
</robot>
