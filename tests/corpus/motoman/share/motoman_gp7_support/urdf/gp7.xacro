<?xml version="1.0" ?>

<robot name="motoman_gp7" xmlns:xacro="http://ros.org/wiki/xacro">
	<xacro:include filename="$(find motoman_gp7_support)/urdf/gp7_macro.xacro" />
	<xacro:motoman_gp7 prefix=""/>
</robot>


