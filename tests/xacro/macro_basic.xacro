<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m" params="n">
<link name="${n}"/>
</xacro:macro>
<xacro:m n="a"/>
<xacro:m n="b"/>
</robot>
