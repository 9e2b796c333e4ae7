<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="v" value="3"/>
<xacro:element xacro:name="link" name="l${v}" extra="${v*2}"><xacro:element xacro:name="${'vis' + 'ual'}"/></xacro:element>
</robot>
