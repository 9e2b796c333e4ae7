<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:if value="1"><a/></xacro:if><xacro:if value="1"><b/></xacro:if>
<xacro:unless value="0">text</xacro:unless>
</robot>
