<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<gazebo xmlns:foo="urn:foo">
<foo:bar a="${1+1}"/>
</gazebo>
</robot>
