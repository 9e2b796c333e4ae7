<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:arg name="use" default="false"/>
<xacro:if value="$(arg use)"><link name="on"/></xacro:if>
<xacro:unless value="$(arg use)"><link name="off"/></xacro:unless>
</robot>
