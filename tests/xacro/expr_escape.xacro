<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<link name="x" a="$${x}" b="$$(arg y)" c="cost: $5" d="$"/>
</robot>
