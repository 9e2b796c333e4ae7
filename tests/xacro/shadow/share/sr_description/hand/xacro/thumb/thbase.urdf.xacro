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

  <xacro:include filename="$(find sr_description)/hand/xacro/thumb/thbase.gazebo.xacro" />
  <xacro:include filename="$(find sr_description)/hand/xacro/thumb/thbase.transmission.xacro" />

  <xacro:macro name="thbase" params="reflect:=^ prefix:=^ parent">
    <link name="${prefix}thbase">
      <inertial>
        <mass value="0.010" />
        <origin xyz="0 0 0" rpy="0 0 0" />
        <inertia ixx="0.00000016" ixy="0.0" ixz="0.0" iyy="0.00000016" iyz="0.0" izz="0.00000016" />
      </inertial>
      <visual>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry name="${prefix}thbase_visual">
          <box size="0.001 0.001 0.001" />
        </geometry>
        <material name="shadow_thbase_material">
          <color rgba="0.5 0.5 0.5 1.0" />
        </material>
      </visual>
      <collision>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry name="${prefix}thbase_collision_geom">
          <sphere radius="0.011" />
        </geometry>
      </collision>
    </link>
    <joint name="${prefix}THJ5" type="revolute">
      <parent link="${parent}" />
      <child link="${prefix}thbase" />
      <origin xyz="${reflect*0.034} -0.00858 0.029" rpy="${-pi/4} 0 ${-reflect*pi/2}" />
      <axis xyz="0 0 ${reflect*-1}" />
      <limit lower="${-60/180*pi}" upper="${60/180*pi}" effort="5.0" velocity="4.0" />
      <dynamics damping="0.2" />
    </joint>
    <gazebo reference="${prefix}THJ5">
      <provideFeedback>1</provideFeedback>
      <implicitSpringDamper>1</implicitSpringDamper>
    </gazebo>
    <!-- extensions -->
    <xacro:thbase_transmission />
    <xacro:thbase_gazebo />
  </xacro:macro>
</robot>
