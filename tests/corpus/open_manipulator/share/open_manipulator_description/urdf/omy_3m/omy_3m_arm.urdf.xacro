<?xml version="1.0" encoding="UTF-8"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
   <xacro:macro name="omy_3m" params="prefix">
      <xacro:property name="meshes_file_direction" value="package://open_manipulator_description/meshes/omy_3m/" />
      <link name="${prefix}link0">
         <visual>
            <origin xyz="0 0 0" rpy="0 0 0" />
            <geometry>
               <mesh filename="${meshes_file_direction}/base_unit.stl" scale="0.001 0.001 0.001" />
            </geometry>
            <material name="grey">
               <color rgba="0.2 0.2 0.2 1" />
            </material>
         </visual>
         <collision>
            <origin xyz="0 0 0.03" rpy="0 0 0" />
            <geometry>
               <cylinder radius="0.08" length="0.05"/>
            </geometry>
         </collision>
         <inertial>
            <origin xyz="-4.021582400e-03 1.308399100e-03 5.507347000e-02" />
            <mass value="1.528748600e+00" />
            <inertia ixx="4.642820300e-03" ixy="4.440553200e-05" ixz="-1.504929600e-04" iyy="4.973695500e-03" iyz="2.075604700e-05" izz="6.407832100e-03" />
         </inertial>
      </link>
      <joint name="${prefix}joint1" type="revolute">
         <parent link="${prefix}link0" />
         <child link="${prefix}link1" />
         <origin xyz="0.0 0.0 0.1715" rpy="0 0 0" />
         <axis xyz="0 0 1" />
         <limit velocity="4.8" effort="1000" lower="${-pi*2.0}" upper="${pi*2.0}" />
         <dynamics damping="0.05" />
      </joint>
      <link name="${prefix}link1">
         <visual>
            <origin xyz="0 0 0" rpy="0 0 0" />
            <geometry>
               <mesh filename="${meshes_file_direction}/link1.stl" scale="0.001 0.001 0.001" />
            </geometry>
            <material name="grey">
               <color rgba="0.2 0.2 0.2 1" />
            </material>
         </visual>
         <collision>
            <origin xyz="0 -0.01 -0.035" rpy="0 0 0" />
            <geometry>
               <cylinder radius="0.055" length="0.1"/>
            </geometry>
         </collision>
         <inertial>
            <origin xyz="-1.106361500e-04 -5.471127000e-03 -1.589773300e-02" />
            <mass value="2.064883200e+00" />
            <inertia ixx="3.033219000e-03" ixy="5.179283800e-06" ixz="3.335796100e-06" iyy="2.727672400e-03" iyz="1.793495300e-04" izz="2.282657600e-03" />
         </inertial>
      </link>
      <joint name="${prefix}joint2" type="revolute">
         <parent link="${prefix}link1" />
         <child link="${prefix}link2" />
         <origin xyz="0 -0.1215 0.0" rpy="0 0 0" />
         <axis xyz="0 1 0" />
         <limit velocity="4.8" effort="1000" lower="${-pi*2.0}" upper="${pi*2.0}" />
         <dynamics damping="0.1" />
      </joint>
      <link name="${prefix}link2">
         <visual>
            <origin xyz="0 0 0" rpy="0 0 0" />
            <geometry>
               <mesh filename="${meshes_file_direction}/link2.stl" scale="0.001 0.001 0.001" />
            </geometry>
            <material name="grey">
               <color rgba="0.2 0.2 0.2 1" />
            </material>
         </visual>
         <collision>
            <origin xyz="-0.005 -0.02 0.13" rpy="0 0 0" />
            <geometry>
               <cylinder radius="0.046" length="0.28"/>
            </geometry>
         </collision>
         <inertial>
            <origin xyz="1.140537900e-05 1.618424400e-02 1.036063400e-01" />
            <mass value="3.679539500e+00" />
            <inertia ixx="5.173191800e-02" ixy="2.395881900e-06" ixz="5.789396000e-05" iyy="5.035340100e-02" iyz="-4.382571600e-04" izz="4.501436000e-03" />
         </inertial>
      </link>
      <joint name="${prefix}joint3" type="revolute">
         <parent link="${prefix}link2" />
         <child link="${prefix}link3" />
         <origin xyz="0 0 0.247" rpy="0 0 0" />
         <axis xyz="0 1 0" />
         <limit velocity="4.8" effort="1000" lower="${-pi*2.0}" upper="${pi*2.0}" />
         <dynamics damping="0.1" />
      </joint>
      <link name="${prefix}link3">
         <visual>
            <origin xyz="0 0 0" rpy="0 0 0" />
            <geometry>
               <mesh filename="${meshes_file_direction}/link3.stl" scale="0.001 0.001 0.001" />
            </geometry>
            <material name="grey">
               <color rgba="0.2 0.2 0.2 1" />
            </material>
         </visual>
         <collision>
            <origin xyz="0 0.125 0.08" rpy="0 0 0" />
            <geometry>
               <cylinder radius="0.042" length="0.19"/>
            </geometry>
         </collision>
         <inertial>
            <origin xyz="7.814868900e-05 1.071848100e-01 1.411726700e-01" />
            <mass value="2.386591600e+00" />
            <inertia ixx="2.269439900e-02" ixy="-9.414242800e-07" ixz="-1.855175700e-05" iyy="2.192008700e-02" iyz="1.917938700e-04" izz="2.776155900e-03" />
         </inertial>
      </link>
      <joint name="${prefix}joint4" type="revolute">
         <parent link="${prefix}link3" />
         <child link="${prefix}link4" />
         <origin xyz="0 0.1215 0.2195" rpy="0 0 0" />
         <axis xyz="0 1 0" />
         <limit velocity="4.8" effort="1000" lower="${-pi*2.0}" upper="${pi*2.0}" />
         <dynamics damping="0.1" />
      </joint>
      <link name="${prefix}link4">
         <visual>
            <origin xyz="0 0 0" rpy="0 0 0" />
            <geometry>
               <mesh filename="${meshes_file_direction}/link4.stl" scale="0.001 0.001 0.001" />
            </geometry>
            <material name="grey">
               <color rgba="0.2 0.2 0.2 1" />
            </material>
         </visual>
         <collision>
            <origin xyz="0 0 0" rpy="1.57 0 0" />
            <geometry>
               <cylinder radius="0.045" length="0.10"/>
            </geometry>
         </collision>
         <inertial>
            <origin xyz="-1.331825600e-04 -1.074666700e-01 1.909068800e-02" />
            <mass value="1.400234700e+00" />
            <inertia ixx="1.754567900e-03" ixy="-4.586337900e-06" ixz="-1.775914200e-06" iyy="1.565214700e-03" iyz="1.533991300e-04" izz="1.215983900e-03" />
         </inertial>
      </link>
      <joint name="${prefix}joint5" type="revolute">
         <parent link="${prefix}link4" />
         <child link="${prefix}link5" />
         <origin xyz="0 -0.113 0" rpy="0 0 0" />
         <axis xyz="0 0 1" />
         <limit velocity="4.8" effort="1000" lower="${-pi*2.0}" upper="${pi*2.0}" />
         <dynamics damping="0.1" />
      </joint>
      <link name="${prefix}link5">
         <visual>
            <origin xyz="0 0 0" rpy="0 0 0" />
            <geometry>
               <mesh filename="${meshes_file_direction}/link5.stl" scale="0.001 0.001 0.001" />
            </geometry>
            <material name="grey">
               <color rgba="0.2 0.2 0.2 1" />
            </material>
         </visual>
         <collision>
            <origin xyz="0 0.01 0.005" rpy="0 0 0" />
            <geometry>
               <cylinder radius="0.043" length="0.05"/>
            </geometry>
         </collision>
         <inertial>
            <origin xyz="1.331825600e-04 -1.909068800e-02 1.099666700e-01" />
            <mass value="1.400234700e+00" />
            <inertia ixx="1.754567900e-03" ixy="-1.775914300e-06" ixz="-4.586337600e-06" iyy="1.215983900e-03" iyz="1.533991300e-04" izz="1.565214700e-03" />
         </inertial>
      </link>
      <joint name="${prefix}joint6" type="revolute">
         <parent link="${prefix}link5" />
         <child link="${prefix}link6" />
         <origin xyz="0 0 0.1155" rpy="0 0 0" />
         <axis xyz="0 1 0" />
         <limit velocity="4.8" effort="1000" lower="${-pi*2.0}" upper="${pi*2.0}" />
         <dynamics damping="0.1" />
      </joint>
      <link name="${prefix}link6">
         <visual>
            <origin xyz="0 0 0" rpy="0 0 0" />
            <geometry>
               <mesh filename="${meshes_file_direction}/link6.stl" scale="0.001 0.001 0.001" />
            </geometry>
            <material name="grey">
               <color rgba="0.2 0.2 0.2 1" />
            </material>
         </visual>
         <collision>
            <origin xyz="0 -0.1 0" rpy="1.57 0 0" />
            <geometry>
               <cylinder radius="0.09" length="0.22"/>
            </geometry>
         </collision>
         <inertial>
            <origin xyz="1.108014600e-05 -8.059405600e-02 9.302933700e-03" />
            <mass value="3.244269200e-01" />
            <inertia ixx="1.939884900e-04" ixy="2.142013200e-07" ixz="-1.234201900e-06" iyy="2.491307000e-04" iyz="-3.893734800e-06" izz="1.653675100e-04" />
         </inertial>
      </link>
   </xacro:macro>
</robot>
