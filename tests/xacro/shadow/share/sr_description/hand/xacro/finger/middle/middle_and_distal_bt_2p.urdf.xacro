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

  <xacro:include filename="$(find sr_description)/hand/xacro/finger/middle/middle.transmission.xacro" />

  <xacro:macro name="middle_and_distal_bt_2p" params="hand_type:=^ hand_version:=^ prefix:=^ link_prefix:=^ joint_prefix:=^ tip_sensor:=^|pst mid_sensor:=^|none parent">
    <link name="${prefix}${link_prefix}middle">
      <inertial>
        <origin xyz="0 0 0.0125" rpy="0 0 0" />
        <mass value="0.017" />
        <inertia ixx="0.0000026" ixy="0.0" ixz="0.0" iyy="0.0000027" iyz="0.0" izz="0.00000087" />
      </inertial>
      <visual>
        <origin xyz="0 0 0" rpy="0 0 1.571" />
        <geometry name="${prefix}${link_prefix}middle_visual">
          <mesh filename="package://sr_description/meshes/components/f_distal/bt_2p/f_distal_bt_2p_adapter.dae" />
        </geometry>
        <material name="LightGrey" />
      </visual>
      <collision>
        <origin xyz="0 0 0.005" rpy="0 0 0" />
        <geometry name="${prefix}${link_prefix}middle_collision_geom">
          <box size="0.001 0.001 0.001"/>
        </geometry>
      </collision>
    </link>
    <gazebo reference="${prefix}${link_prefix}middle">
      <xacro:unless value="${mid_sensor == 'none'}">
        <sensor type="contact" name="${prefix}${link_prefix}middle_contact">
          <always_on>1</always_on>
          <update_rate>1000.0</update_rate>
          <contact>
            <collision>${prefix}${link_prefix}middle_collision</collision>
            <topic>${prefix}${link_prefix}middle_collision</topic>
          </contact>
          <plugin name="${prefix}${link_prefix}middle_gazebo_ros_bumper_controller" filename="libgazebo_ros_bumper.so">
            <updateRate>100.0</updateRate>
            <frameName>${prefix}${link_prefix}middle</frameName>
            <bumperTopicName>contacts/${prefix}${link_prefix}/middle</bumperTopicName>
          </plugin>
        </sensor>
      </xacro:unless>
      <material>Gazebo/FlatBlack</material>
    </gazebo>
    <joint name="${prefix}${joint_prefix}J2" type="revolute">
      <parent link="${parent}" />
      <child link="${prefix}${link_prefix}middle" />
      <origin xyz="0 0 0.045" rpy="0 0 0" />
      <axis xyz="1 0 0" />
      <limit lower="0" upper="${pi/2}" effort="2.0" velocity="2.0" />
      <dynamics damping="0.1" />
    </joint>
    <gazebo reference="${prefix}${joint_prefix}J2">
      <provideFeedback>1</provideFeedback>
      <implicitSpringDamper>1</implicitSpringDamper>
    </gazebo>
    <link name="${prefix}${link_prefix}_J1_dummy">
      <inertial>
        <origin xyz="0 0 0.012" />
        <mass value="0.001" />
        <inertia ixx="0.00000001" ixy="0.0" ixz="0.0" iyy="0.00000001" iyz="0.0" izz="0.00000001" />
      </inertial>
    </link>
    <joint name="${prefix}${joint_prefix}J1" type="revolute">
      <parent link="${prefix}${link_prefix}middle" />
      <child link="${prefix}${link_prefix}_J1_dummy" />
      <origin xyz="0 0 0.02" rpy="0 0 0" />
      <axis xyz="1 0 0" />
      <limit lower="${20*pi/180}" upper="${20.1*pi/180}" effort="0.0" velocity="2.0" />
      <dynamics damping="0.5" />
    </joint>
    <gazebo reference="${prefix}${joint_prefix}J1">
      <provideFeedback>1</provideFeedback>
      <implicitSpringDamper>1</implicitSpringDamper>
    </gazebo>
    <xacro:middle_transmission />
    <link name="${prefix}${link_prefix}distal">
      <inertial>
        <origin xyz="0.0 -0.009 0.035" rpy="0 0 0" />
        <!-- approximated only FIXME -->
        <mass value="0.012" />
        <inertia ixx="0.00000094" ixy="0.0" ixz="0.0" iyy="0.0000011" iyz="0.0" izz="0.00000053" />
      </inertial>
      <visual>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry name="${prefix}${link_prefix}distal_visual">
          <mesh filename="package://sr_description/meshes/components/f_distal/bt_2p/f_distal_bt_2p.dae"
                scale="0.0254 0.0254 0.0254" />
        </geometry>
      </visual>
      <collision>
        <geometry name="${prefix}${link_prefix}distal_collision_geom">
          <mesh filename="package://sr_description/meshes/components/f_distal/bt_2p/f_distal_bt_2p.dae"
                scale="0.0254 0.0254 0.0254" />
        </geometry>
      </collision>
    </link>
    <gazebo reference="${prefix}${link_prefix}distal">
      <xacro:unless value="${tip_sensor == 'none'}">
        <sensor type="contact" name="${prefix}${link_prefix}distal_contact">
          <always_on>1</always_on>
          <update_rate>1000.0</update_rate>
          <contact>
            <collision>${prefix}${link_prefix}distal_collision</collision>
            <topic>${prefix}${link_prefix}distal_collision</topic>
          </contact>
          <plugin name="${prefix}${link_prefix}distal_gazebo_ros_bumper_controller" filename="libgazebo_ros_bumper.so">
            <updateRate>100.0</updateRate>
            <frameName>${prefix}${link_prefix}distal</frameName>
            <bumperTopicName>contacts/${prefix}${link_prefix}/distal</bumperTopicName>
          </plugin>
        </sensor>
      </xacro:unless>
      <selfCollide>true</selfCollide>
    </gazebo>
    <joint name="${prefix}${joint_prefix}_distal_joint" type="fixed">
      <parent link="${prefix}${link_prefix}middle" />
      <child link="${prefix}${link_prefix}distal" />
      <origin xyz="0 0.0 0.008" rpy="0 0 0" />
    </joint>
    <!-- extra link to imaginary sphere in fingertip for FK/IK calculations -->
    <link name="${prefix}${link_prefix}tip">
      <inertial>
        <mass value="0.001" />
        <origin xyz="0 0 0" rpy="0 0 0" />
        <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
      </inertial>
    </link>
    <gazebo reference="${prefix}${joint_prefix}tip">
      <material name="Gazebo/RedGlow" />
    </gazebo>
    <joint name="${prefix}${joint_prefix}tip" type="fixed">
      <parent link="${prefix}${link_prefix}_J1_dummy" />
      <child link="${prefix}${link_prefix}tip" />
      <origin xyz="0.0 0.004 0.029" rpy="0 0 0" />
      <!-- approximated only FIXME -->
    </joint>
  </xacro:macro>
</robot>
