<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="y" value="${xacro.load_yaml('inc/data.yaml')}"/>
<link name="x" v="${[i*2 for i in y.list]}" k="${'mass' in y}"/>
</robot>
