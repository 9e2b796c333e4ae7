<?xml version="1.0" ?>

<robot name="abb_irb2400" xmlns:xacro="http://ros.org/wiki/xacro">
	<xacro:include filename="$(find abb_irb2400_support)/urdf/irb2400_macro.xacro"/>
	<xacro:abb_irb2400 prefix=""/>
</robot>
