<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="a" value="1"/>
<!-- xacro:eval-comments -->
<!-- a=${a} -->
<link name="x"/>
<!-- not ${a} -->
<!-- xacro:eval-comments:on -->
<!-- on ${a} -->
<!-- xacro:eval-comments:off -->
<!-- off ${a} -->
</robot>
