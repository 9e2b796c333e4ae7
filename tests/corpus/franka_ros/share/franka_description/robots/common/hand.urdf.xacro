<?xml version="1.0" encoding="utf-8"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="hand">
  <xacro:include filename="$(find franka_description)/robots/common/utils.xacro" />
  <xacro:include filename="franka_hand.xacro"/>
  <xacro:franka_hand arm_id="panda" safety_distance="0.03"/>
</robot>
