<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:if value="1.0"><link name="a"/></xacro:if>
</robot>
