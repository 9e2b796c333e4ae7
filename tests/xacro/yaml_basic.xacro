<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="y" value="${xacro.load_yaml('inc/data.yaml')}"/>
<link name="${y.name}" m="${y.mass * 2}" l="${y.list[1]}" d="${y['nested']['k']}" a="${y.angle}"/>
</robot>
