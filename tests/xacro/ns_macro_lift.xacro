<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m" xmlns:bar="urn:bar"><bar:x/></xacro:macro>
<link name="l"><xacro:m/></link>
</robot>
