<?xml version="1.0"?>
<!--
 Software License Agreement (BSD License)
 Copyright © 2022 belongs to Shadow Robot Company Ltd.
 All rights reserved.
 Redistribution and use in source and binary forms, with or without modification,
 are permitted provided that the following conditions are met:
   1. Redistributions of source code must retain the above copyright notice,
      this list of conditions and the following disclaimer.
   2. Redistributions in binary form must reproduce the above copyright notice,
      this list of conditions and the following disclaimer in the documentation
      and/or other materials provided with the distribution.
   3. Neither the name of Shadow Robot Company Ltd nor the names of its contributors
      may be used to endorse or promote products derived from this software without
      specific prior written permission.
 This software is provided by Shadow Robot Company Ltd "as is" and any express
 or implied warranties, including, but not limited to, the implied warranties of
 merchantability and fitness for a particular purpose are disclaimed. In no event
 shall the copyright holder be liable for any direct, indirect, incidental, special,
 exemplary, or consequential damages (including, but not limited to, procurement of
 substitute goods or services; loss of use, data, or profits; or business interruption)
 however caused and on any theory of liability, whether in contract, strict liability,
 or tort (including negligence or otherwise) arising in any way out of the use of this
 software, even if advised of the possibility of such damage.
-->

<robot xmlns:xacro="http://www.ros.org/wiki/xacro"
       xmlns:sensor="http://playerstage.sourceforge.net/gazebo/xmlschema/#sensor"
       xmlns:controller="http://playerstage.sourceforge.net/gazebo/xmlschema/#controller"
       xmlns:joint="http://playerstage.sourceforge.net/gazebo/xmlschema/#slider"
       xmlns:interface="http://playerstage.sourceforge.net/gazebo/xmlschema/#interface"
       xmlns:body="http://playerstage.sourceforge.net/gazebo/xmlschema/#body"
       xmlns:geom="http://playerstage.sourceforge.net/gazebo/xmlschema/#geom">

  <xacro:include filename="$(find sr_description)/hand/xacro/finger/knuckle/knuckle.gazebo.xacro" />
  <xacro:include filename="$(find sr_description)/hand/xacro/finger/knuckle/knuckle.transmission.xacro" />

  <xacro:macro name="knuckle" params="hand_type:=^ hand_version:=^ prefix:=^ link_prefix:=^ joint_prefix:=^ parent *origin">
    <link name="${prefix}${link_prefix}knuckle">
      <inertial>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <mass value="0.008" />
        <inertia ixx="0.00000026" ixy="0.0" ixz="0.0" iyy="0.00000026" iyz="0.0" izz="0.00000032" />
      </inertial>
      <visual>
        <origin xyz="0 0 0.0005" rpy="0 0 0" />
        <geometry name="${prefix}${link_prefix}knuckle_visual">
          <mesh filename="package://sr_description/meshes/components/f_knuckle/f_knuckle_${hand_version}.dae" scale="0.001 0.001 0.001" />
        </geometry>
        <material name="LightGrey" />
      </visual>
      <collision>
        <origin xyz="0 0 0" rpy="0 1.5708 0" />
        <geometry name="${prefix}${link_prefix}knuckle_collision_geom">
          <cylinder radius="0.007" length="0.014" />
        </geometry>
      </collision>
    </link>
    <joint name="${prefix}${joint_prefix}J4" type="revolute">
      <parent link="${parent}" />
      <child link="${prefix}${link_prefix}knuckle" />
      <!--<origin xyz="0.033 0 0.095" rpy="0 0 0" />-->
      <xacro:insert_block name="origin" />
      <xacro:insert_block name="axis" />
      <limit lower="${-20/180*pi}" upper="${20/180*pi}" effort="2" velocity="2.0" />
      <dynamics damping="0.1" />
    </joint>
    <gazebo reference="${prefix}${joint_prefix}J4">
      <provideFeedback>1</provideFeedback>
      <implicitSpringDamper>1</implicitSpringDamper>
    </gazebo>
    <!-- extensions -->
    <xacro:knuckle_transmission />
    <xacro:knuckle_gazebo />
  </xacro:macro>
</robot>
