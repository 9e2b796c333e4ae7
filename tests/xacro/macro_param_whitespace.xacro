<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m" params="  a
   b:=2	 c  ">
<link name="${a}${b}${c}"/>
</xacro:macro>
<xacro:m a="1" c="3"/>
</robot>
