<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m" params="a b:=2 c='x y' d:=${1+1}">
<link name="${a}" b="${b}" c="${c}" d="${d}"/>
</xacro:macro>
<xacro:m a="1"/>
<xacro:m a="1" b="3" c="z"/>
</robot>
