<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="outer">
<xacro:macro name="inner"><link name="inner"/></xacro:macro>
<xacro:inner/>
</xacro:macro>
<xacro:outer/>
<xacro:inner/>
</robot>
