<?xml version="1.0" ?>
<robot name="kuka_kr210" xmlns:xacro="http://wiki.ros.org/xacro">
  <xacro:include filename="$(find kuka_kr210_support)/urdf/kr210l150_macro.xacro"/>
  <xacro:kuka_kr210l150 prefix=""/>
</robot>
