<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<link name="x" a="${bool(0)}" b="${int('7')}" c="${str(1.5)}" d="${len('abc')}" e="${max(1,5)} ${min(2,3)}"/>
</robot>
