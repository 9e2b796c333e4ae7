<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m" params="*a **b">
<link name="x">
<xacro:insert_block name="a"/>
<xacro:insert_block name="b"/>
</link>
</xacro:macro>
<xacro:m>
<origin xyz="0 0 0"/>
<container>
<visual/>
<collision/>
</container>
</xacro:m>
</robot>
