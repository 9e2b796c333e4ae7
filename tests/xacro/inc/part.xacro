<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="part_prop" value="pp"/>
<xacro:macro name="part" params="n">
<link name="part_${n}" prop="${part_prop}"/>
</xacro:macro>
</robot>
