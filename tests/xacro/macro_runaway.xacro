<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="r" params="n">
<xacro:r n="${n+1}"/>
</xacro:macro>
<xacro:r n="0"/>
</robot>
