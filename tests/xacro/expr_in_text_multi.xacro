<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<link name="x">
  a=${1+1} b=${"q"}
</link>
</robot>
