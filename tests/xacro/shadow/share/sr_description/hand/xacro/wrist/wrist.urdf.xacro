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

<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="$(find sr_description)/hand/xacro/wrist/wrist.transmission.xacro" />

  <xacro:macro name="wrist" params="hand_type:=^ hand_version:=^ prefix:=^ reflect:=^ parent *origin">
    <link name="${prefix}wrist">
      <inertial>
        <origin xyz="0 0 0.029" rpy="0 0 0" />
        <mass value="0.1" />
        <inertia ixx="0.000035" ixy="0.0" ixz="0.0" iyy="0.000064" iyz="0.0" izz="0.0000438" />
      </inertial>
      <visual>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry name="${prefix}wrist_visual">
          <mesh filename="package://sr_description/meshes/components/wrist/wrist_${hand_version}.dae"
          scale="${reflect*0.001} 0.001 0.001" />
        </geometry>
        <material name="LightGrey" />
      </visual>
      <collision>
        <origin xyz="0 0 0" rpy="1.5708 1.5708 0" />
        <geometry name="${prefix}wrist_collision_geom">
          <cylinder radius="0.0135" length="0.030" />
        </geometry>
      </collision>
      <collision>
        <origin xyz="${reflect*-0.026} 0 0.034" rpy="0 1.5708 0" />
        <geometry>
          <cylinder radius="0.011" length="0.010" />
        </geometry>
      </collision>
      <collision>
        <origin xyz="${reflect*0.031} 0 0.034" rpy="0 1.5708 0" />
        <geometry>
          <cylinder radius="0.011" length="0.010" />
        </geometry>
      </collision>
      <collision>
        <origin xyz="${reflect*-0.021} 0 0.011" rpy="0 ${reflect*0.7854} 0" />
        <geometry>
          <box size="0.027 0.018 0.010" />
        </geometry>
      </collision>
      <collision>
        <origin xyz="${reflect*0.026} 0 0.010" rpy="0 ${reflect*-0.7854} 0" />
        <geometry>
          <box size="0.027 0.018 0.010" />
        </geometry>
      </collision>
    </link>
    <gazebo reference="${prefix}wrist">
      <material>Gazebo/White</material>
      <selfCollide>false</selfCollide>
    </gazebo>
    <joint name="${prefix}WRJ2" type="revolute">
      <parent link="${parent}" />
      <child link="${prefix}wrist" />
      <xacro:insert_block name="origin" />
      <axis xyz="0 ${reflect} 0" />
      <limit lower="${-30/180*pi}" upper="${10/180*pi}" effort="10" velocity="2.0" />
      <dynamics damping="0.1" />
    </joint>
    <gazebo reference="${prefix}WRJ2">
      <provideFeedback>1</provideFeedback>
      <implicitSpringDamper>1</implicitSpringDamper>
    </gazebo>
    <!-- extensions -->
    <xacro:shadowhand_wrist_transmission />
  </xacro:macro>
</robot>
