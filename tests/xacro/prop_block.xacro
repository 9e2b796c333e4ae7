<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="blk">
<origin xyz="1 2 3"/>
<inertial/>
</xacro:property>
<link name="x">
<xacro:insert_block name="blk"/>
</link>
</robot>
