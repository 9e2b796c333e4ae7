<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="a" value="'1.5'"/>
<link name="x" t="${type(a).__name__ if False else a + 'x'}"/>
</robot>
