<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m" params="*b">
<link name="x"><xacro:insert_block name="b"/></link>
</xacro:macro>
<xacro:m>
<xacro:if value="false"><bad/></xacro:if>
<good/>
</xacro:m>
</robot>
