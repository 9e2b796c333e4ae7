<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m" params="*a *b">
<xacro:insert_block name="b"/>
<xacro:insert_block name="a"/>
</xacro:macro>
<link name="x"><xacro:m>text ignored
<first/>
<!-- c -->
<second/>
</xacro:m></link>
</robot>
