<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<link name="x"><xacro:attribute name="" value="1"/></link>
</robot>
