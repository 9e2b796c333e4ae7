<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m" params="*a">
<link name="x">
<xacro:insert_block name="a"/>
<xacro:insert_block name="a"/>
</link>
</xacro:macro>
<xacro:m>
<origin xyz="${1+1} 0 0"/>
</xacro:m>
</robot>
