<?xml version="1.0" ?>
<robot name="fanuc_lrmate200ic" xmlns:xacro="http://wiki.ros.org/xacro">
  <xacro:include filename="$(find fanuc_lrmate200ic_support)/urdf/lrmate200ic_macro.xacro"/>
  <xacro:fanuc_lrmate200ic prefix=""/>
</robot>
