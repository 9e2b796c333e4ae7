<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="blk"><origin/></xacro:property>
<xacro:macro name="m"><link name="x"><xacro:insert_block name="blk"/></link></xacro:macro>
<xacro:m/>
</robot>
