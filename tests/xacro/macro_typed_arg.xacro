<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m" params="v">
<link name="x" t="${v * 2}"/>
</xacro:macro>
<xacro:m v="1.5"/>
<xacro:m v="3"/>
</robot>
