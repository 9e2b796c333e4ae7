<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m"><xacro:include filename="inc/plain.xacro"/></xacro:macro>
<link name="x"><xacro:m/></link>
</robot>
