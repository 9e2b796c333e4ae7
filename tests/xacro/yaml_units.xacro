<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="y" value="${xacro.load_yaml('inc/units.yaml')}"/>
<link name="x" a="${y.a}" b="${y.b}" c="${y.c}" d="${y.d}"/>
</robot>
