<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="ü" value="grün"/>
<link name="${ü}" s="${'ä' * 2}" l="${len('日本')}">Ωmega ${ü}</link>
</robot>
