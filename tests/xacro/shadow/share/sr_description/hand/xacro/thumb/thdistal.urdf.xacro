<?xml version="1.0"?>
<!--
 Software License Agreement (BSD License)
 Copyright © 2022, 2023 belongs to Shadow Robot Company Ltd.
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

  <xacro:include filename="$(find sr_description)/hand/xacro/thumb/thdistal.gazebo.xacro" />
  <xacro:include filename="$(find sr_description)/hand/xacro/thumb/thdistal.transmission.xacro" />

  <xacro:macro name="thdistal" params="tip_sensor:=^|pst prefix:=^ parent">
    <xacro:if value="${tip_sensor == 'bt_2p'}">
      <link name="${prefix}thdistal_J1_dummy">
        <inertial>
          <origin xyz="0 0 0" rpy="0 0 0" />
          <mass value="0.001" />
          <inertia ixx="0.00000001" ixy="0.0" ixz="0.0"
          iyy="0.00000001" iyz="0.0" izz="0.00000001" />
        </inertial>
      </link>
      <joint name="${prefix}THJ1" type="revolute">
        <parent link="${parent}" />
        <child link="${prefix}thdistal_J1_dummy" />
        <origin xyz="0 0 0.02" rpy="0 0 0" />
        <axis xyz="1 0 0" />
        <limit lower="${20*pi/180}" upper="${20.1*pi/180}" effort="0.0" velocity="2.0" />
        <dynamics damping="0.5" />
      </joint>
      <gazebo reference="${prefix}THJ1">
        <provideFeedback>1</provideFeedback>
        <implicitSpringDamper>1</implicitSpringDamper>
      </gazebo>
      <link name="${prefix}thdistal">
        <inertial>
          <origin xyz="-0.009 0.0 0.035" rpy="0 0 ${-pi/2}" />
          <!-- approximated only FIXME -->
          <mass value="0.008" />
          <inertia ixx="0.0000011" ixy="0.0" ixz="0.0" iyy="0.0000011" iyz="0.0" izz="0.0000005" />
        </inertial>
        <visual>
          <origin xyz="0 0 0" rpy="0 0 0" />
          <geometry name="${prefix}th_distal_visual">
            <mesh filename="package://sr_description/meshes/components/th_distal/bt_2p/th_distal_bt_2p.dae"
            scale="0.0254 0.0254 0.0254" />
          </geometry>
        </visual>
        <collision>
          <geometry name="${prefix}th_distal_collision_geom">
            <mesh filename="package://sr_description/meshes/components/th_distal/bt_2p/th_distal_bt_2p.dae"
            scale="0.0254 0.0254 0.0254" />
          </geometry>
        </collision>
      </link>
      <gazebo reference="${prefix}thdistal">
        <sensor type="contact" name="${prefix}thdistal_contact">
          <always_on>1</always_on>
          <update_rate>1000.0</update_rate>
          <contact>
            <collision>${prefix}thdistal_geom</collision>
            <topic>${prefix}thdistal_collision</topic>
          </contact>
          <plugin name="${prefix}thdistal_gazebo_ros_bumper_controller" filename="libgazebo_ros_bumper.so">
            <alwaysOn>true</alwaysOn>
            <frameName>${prefix}thdistal</frameName>
            <updateRate>100.0</updateRate>
            <bumperTopicName>contacts/${prefix}th/distal</bumperTopicName>
          </plugin>
        </sensor>
        <selfCollide>true</selfCollide>
        <material>BiotacGreen</material>
      </gazebo>
      <joint name="${prefix}th_distal_joint" type="fixed">
        <parent link="${prefix}thmiddle" />
        <child link="${prefix}thdistal" />
        <origin xyz="0 0.0 0.01" rpy="0 0 0" />
      </joint>
      <!-- extra link to imaginary sphere in fingertip for FK/IK calculations -->
      <link name="${prefix}thtip">
        <inertial>
          <mass value="0.001" />
          <origin xyz="0 0 0" rpy="0 0 0" />
          <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0" />
        </inertial>
      </link>
      <gazebo reference="${prefix}thtip">
        <material name="LightGrey" />
      </gazebo>
      <joint name="${prefix}thtip" type="fixed">
        <parent link="${prefix}thdistal_J1_dummy" />
        <child link="${prefix}thtip" />
        <origin xyz="0.0 0.004 ${0.032}" rpy="0 0 0" />
        <!-- approximated only FIXME -->
      </joint>
    </xacro:if>
    <xacro:unless value="${tip_sensor == 'bt_2p'}">
      <!-- common -->
      <link name="${prefix}thdistal">
        <inertial>
          <mass value="0.016" />
          <origin xyz="0 0 0.01375" rpy="0 0 0" />
          <inertia ixx="0.0000021" ixy="0.0" ixz="0.0" iyy="0.0000022" iyz="0.0" izz="0.000001" />
        </inertial>
        <visual>
          <origin xyz="0 0 0" rpy="0 0 0" />
          <geometry name="${prefix}thdistal_visual">
            <xacro:if value="${tip_sensor == 'pst'}">
              <mesh filename="package://sr_description/meshes/components/th_distal/pst/th_distal_pst.dae"
                    scale="0.001 0.001 0.001" />
            </xacro:if>
            <xacro:if value="${tip_sensor == 'bt_sp'}">
              <mesh filename="package://sr_description/meshes/components/th_distal/bt_sp/th_distal_bt_sp.dae"
                    scale="0.001 0.001 0.001" />
            </xacro:if>
            <xacro:if value="${tip_sensor == 'bt_2p'}">
              <mesh filename="package://sr_description/meshes/components/th_distal/bt_2p/th_distal_bt_2p.dae"
                    scale="0.001 0.001 0.001" />
            </xacro:if>
          </geometry>
          <material name="shadow_thmiddle_material">
            <color rgba="0.2 0.2 0.2 1.0" />
          </material>
        </visual>
        <collision>
          <origin xyz="0 0 0" rpy="0 0 0" />
          <geometry name="${prefix}thmiddle_collision_geom">
            <xacro:if value="${tip_sensor == 'pst'}">
              <mesh filename="package://sr_description/meshes/components/th_distal/pst/th_distal_pst.dae"
                    scale="0.001 0.001 0.001" />
            </xacro:if>
            <xacro:if value="${tip_sensor == 'bt_sp'}">
              <mesh filename="package://sr_description/meshes/components/th_distal/bt_sp/th_distal_bt_sp.dae"
                    scale="0.001 0.001 0.001" />
            </xacro:if>
            <xacro:if value="${tip_sensor == 'bt_2p'}">
              <mesh filename="package://sr_description/meshes/components/th_distal/bt_2p/th_distal_bt_2p.dae"
                    scale="0.001 0.001 0.001" />
            </xacro:if>
          </geometry>
        </collision>
      </link>
      <joint name="${prefix}THJ1" type="revolute">
        <parent link="${parent}" />
        <child link="${prefix}thdistal" />
        <origin xyz="0 0 0.032" rpy="0 0 0" />
        <axis xyz="1 0 0" />
        <limit lower="-${15.0*pi/180}" upper="${90.0*pi/180}" effort="1.0" velocity="4.0" />
        <dynamics damping="0.2" />
      </joint>
      <gazebo reference="${prefix}THJ1">
        <provideFeedback>1</provideFeedback>
        <implicitSpringDamper>1</implicitSpringDamper>
      </gazebo>
      <link name="${prefix}thtip">
        <inertial>
          <mass value="0.001" />
          <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
        </inertial>
      </link>
      <joint name="${prefix}thtip" type="fixed">
        <parent link="${prefix}thdistal" />
        <child link="${prefix}thtip" />
        <origin xyz="0 0 0.0275" rpy="0 0 0" />
      </joint>
      <xacro:thdistal_gazebo />
    </xacro:unless>
    <!-- extensions -->
    <xacro:thdistal_transmission />
  </xacro:macro>
</robot>
