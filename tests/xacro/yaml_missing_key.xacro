<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="y" value="${load_yaml('inc/data.yaml')}"/>
<link name="${y.nope}"/>
</robot>
