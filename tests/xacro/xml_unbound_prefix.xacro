<?xml version="1.0"?>
<robot name="t">
<xacro:property name="a" value="1"/>
</robot>
