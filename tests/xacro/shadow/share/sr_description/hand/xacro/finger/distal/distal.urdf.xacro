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

  <xacro:include filename="$(find sr_description)/hand/xacro/finger/distal/distal.gazebo.xacro" />
  <xacro:include filename="$(find sr_description)/hand/xacro/finger/distal/distal.transmission.xacro" />

  <xacro:macro name="distal" params="prefix:=^ link_prefix:=^ joint_prefix:=^ tip_sensor:=^|pst parent">
    <link name="${prefix}${link_prefix}distal">
      <inertial>
        <mass value="0.012" />
        <origin xyz="0 0 0.012" />
        <inertia ixx="0.00000094" ixy="0.0" ixz="0.0" iyy="0.0000011" iyz="0.0" izz="0.00000053" />
      </inertial>
      <visual>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry name="${prefix}${link_prefix}distal_visual">
          <xacro:if value="${tip_sensor == 'pst'}">
            <mesh filename="package://sr_description/meshes/components/f_distal/pst/f_distal_pst.dae"
                  scale="0.001 0.001 0.001" />
          </xacro:if>
          <xacro:if value="${tip_sensor == 'bt_sp'}">
            <mesh filename="package://sr_description/meshes/components/f_distal/bt_sp/f_distal_bt_sp.dae"
                  scale="0.001 0.001 0.001" />
          </xacro:if>
          <xacro:if value="${tip_sensor == 'bt_2p'}">
            <mesh filename="package://sr_description/meshes/components/f_distal/bt_2p/f_distal_bt_2p.dae" />
          </xacro:if>
        </geometry>
      </visual>
      <collision>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry name="${prefix}${link_prefix}distal_collision_geom">
          <xacro:if value="${tip_sensor == 'pst'}">
            <mesh filename="package://sr_description/meshes/components/f_distal/pst/f_distal_pst.dae"
                  scale="0.001 0.001 0.001" />
          </xacro:if>
          <xacro:if value="${tip_sensor == 'bt_sp'}">
            <mesh filename="package://sr_description/meshes/components/f_distal/bt_sp/f_distal_bt_sp.dae"
                  scale="0.001 0.001 0.001" />
          </xacro:if>
          <xacro:if value="${tip_sensor == 'bt_2p'}">
            <mesh filename="package://sr_description/meshes/components/f_distal/bt_2p/f_distal_bt_2p.dae" />
          </xacro:if>
        </geometry>
      </collision>
    </link>
    <xacro:unless value="${tip_sensor == 'bt_2p'}">
      <joint name="${prefix}${joint_prefix}J1" type="revolute">
        <parent link="${parent}" />
        <child link="${prefix}${link_prefix}distal" />
        <origin xyz="0 0 0.025" rpy="0 0 0" />
        <axis xyz="1 0 0" />
        <!-- standard distal joint -->
        <limit lower="0" upper="${pi/2}" effort="2" velocity="2.0" />
        <dynamics damping="0.1" />
      </joint>
      <gazebo reference="${prefix}${joint_prefix}J1">
        <provideFeedback>1</provideFeedback>
        <implicitSpringDamper>1</implicitSpringDamper>
      </gazebo>
      <link name="${prefix}${link_prefix}tip">
        <inertial>
          <mass value="0.001" />
          <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
        </inertial>
      </link>
      <joint name="${prefix}${joint_prefix}tip" type="fixed">
        <parent link="${prefix}${link_prefix}distal" />
        <child link="${prefix}${link_prefix}tip" />
        <origin xyz="0 0 0.026" rpy="0 0 0" />
      </joint>
    </xacro:unless>
    <!-- extensions -->
    <xacro:distal_gazebo />
  </xacro:macro>
</robot>
