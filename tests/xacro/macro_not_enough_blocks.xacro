<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m" params="*a *b">
<xacro:insert_block name="a"/>
</xacro:macro>
<xacro:m>
<origin/>
</xacro:m>
</robot>
