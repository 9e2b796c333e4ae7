<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="t" value="link"/>
<xacro:element xacro:name="${t}" name="dyn">
<xacro:element xacro:name="vis${'ual'}"/>
</xacro:element>
</robot>
