<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m" params="**content">
<link name="x"><visual><xacro:insert_block name="content"/></visual></link>
</xacro:macro>
<xacro:m>
<anything>
<geometry/>
<material name="m"/>
</anything>
</xacro:m>
</robot>
