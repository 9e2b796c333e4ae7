<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<link name="x"><mesh filename="$(find capstan_xt_pkg)/m.stl"/></link>
</robot>
