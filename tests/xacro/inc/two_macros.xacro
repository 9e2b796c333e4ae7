<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="second" params="v"><link name="second_${v}"/></xacro:macro>
<xacro:macro name="first" params="v"><xacro:second v="${v}"/></xacro:macro>
</robot>
