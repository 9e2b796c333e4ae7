<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:if value="maybe"><link name="a"/></xacro:if>
</robot>
