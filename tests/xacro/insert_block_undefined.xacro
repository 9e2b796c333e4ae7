<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<link name="x"><xacro:insert_block name="nope"/></link>
</robot>
