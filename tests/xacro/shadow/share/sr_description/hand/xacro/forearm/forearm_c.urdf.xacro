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
  <xacro:macro name="dark_grey" >
    <material name="dark_grey">
      <color rgba="0.21961 0.21961 0.21961 1.0" />
    </material>
  </xacro:macro>
  <xacro:macro name="grey" >
    <material name="Grey">
      <color rgba="0.90000 0.90000 0.90000 1.0" />
    </material>
  </xacro:macro>
  <xacro:macro name="forearm" params="hand_type:=^ hand_version:=^ prefix:=^">
    <link name="${prefix}forearm">
      <inertial>
        <origin xyz="0 0 0.09" rpy="0 0 0" />
        <mass value="3.0" />
        <inertia ixx="0.0138" ixy="0.0" ixz="0.0" iyy="0.0138" iyz="0.0" izz="0.00744" />
      </inertial>
      <visual>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry name="${prefix}forearm_visual">
          <mesh filename="package://sr_description/meshes/components/forearm/forearm_${hand_version}.dae"/>
        </geometry>
        <material name="Grey" />
      </visual>
      <collision>
        <origin xyz="0 0 0.185" rpy="0 0 0" />
        <geometry name="${prefix}forearm_collision">
          <cylinder radius="0.075" length="0.37" />
        </geometry>
        <xacro:dark_grey/>
      </collision>
      <!-- wrist mount -->
      <collision>
        <origin xyz="0 0 0.395" rpy="0 0 0" />
        <geometry>
          <box size="0.03 0.04 0.06" />
        </geometry>
      </collision>
    </link>
    <gazebo reference="${prefix}forearm">
      <selfCollide>false</selfCollide>
    </gazebo>
  </xacro:macro>
</robot>
