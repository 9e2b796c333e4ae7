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

  <xacro:include filename="$(find sr_description)/hand/xacro/palm/palm.gazebo.xacro" />
  <xacro:include filename="$(find sr_description)/hand/xacro/palm/imu.urdf.xacro" />

  <xacro:macro name="palm" params="hand_type:=^ hand_version:=^ prefix:=^ reflect:=^ parent">
    <link name="${prefix}palm">
      <inertial>
        <origin xyz="0 0 0.035" rpy="0 0 0" />
        <mass value="0.3" />
        <inertia ixx="0.0003581" ixy="0.0" ixz="0.0" iyy="0.0005287" iyz="0.0" izz="0.000191" />
      </inertial>
      <visual>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry name="${prefix}palm_visual">
          <mesh filename="package://sr_description/meshes/components/palm/palm_${hand_version}.dae"
          scale="${reflect*0.001} 0.001 0.001" />
        </geometry>
        <material name="Grey" />
      </visual>
      <collision>
        <origin xyz="${reflect*0.011} 0.0085 0.038" rpy="0 0 0" />
        <geometry name="${prefix}palm_collision_geom">
          <box size="0.062 0.007 0.098" />
        </geometry>
      </collision>
      <collision>
        <origin xyz="${reflect*0.0005} -0.0035 0.038" rpy="0 0 0" />
        <geometry>
          <box size="0.041 0.017 0.098" />
        </geometry>
      </collision>
      <!-- palm complement below first finger -->
      <collision>
        <origin xyz="${reflect*0.0315} -0.0035 0.073" rpy="0 0 0" />
        <geometry>
          <box size="0.021 0.017 0.028" />
        </geometry>
      </collision>
      <!-- thumb pulp side -->
      <collision>
        <origin xyz="${reflect*0.0315} -0.0085 0.001" rpy="0 0 0" />
        <geometry>
          <box size="0.021 0.027 0.024" />
        </geometry>
      </collision>
      <!-- thumb pulp central -->
      <collision>
        <origin xyz="${reflect*0.01} -0.017 0.011" rpy="0 0 0" />
        <geometry>
          <box size="0.022 0.010 0.044" />
        </geometry>
      </collision>
      <!-- above middle finger-->
      <collision>
        <origin xyz="${reflect*0.011} 0 0.089" rpy="0 0 0" />
        <geometry>
          <box size="0.018 0.024 0.004" />
        </geometry>
      </collision>
      <!-- metacarpal side-->
      <collision>
        <origin xyz="${reflect*-0.030} 0 0.009" rpy="0 0 0" />
        <geometry>
          <box size="0.020 0.024 0.040" />
        </geometry>
      </collision>
    </link>
    <joint name="${prefix}ee_fixed_joint" type="fixed">
      <parent link="${prefix}palm" />
      <child link = "${prefix}manipulator" />
      <origin xyz="0.0 0.0 0.05" rpy="0.0 0.0 0.0" />
    </joint>
    <link name="${prefix}manipulator" />
    <!-- No wrist joints in a Lite palm -->
    <!-- extensions -->
    <xacro:imu_sensor />
    <xacro:shadowhand_palm_gazebo />
  </xacro:macro>
</robot>
