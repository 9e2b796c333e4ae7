<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="f" value="inc/part.xacro"/>
<xacro:include filename="${f}"/>
<xacro:part n="v"/>
</robot>
