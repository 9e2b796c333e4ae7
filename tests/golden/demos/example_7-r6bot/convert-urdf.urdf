<robot name="r6bot">

  
  

  



  <!-- create link fixed to the "world" -->
  <link name="world"/>

  

  
  

  


  
    <link name="base_link">
      <visual>
        <origin xyz="0 0 0" rpy="0 0 0"/>
        <geometry>
          <mesh filename="package://ros2_control_demo_description/r6bot/meshes/visual/link_0.dae"/>
        </geometry>
      </visual>
      <collision>
        <origin xyz="0 0 0" rpy="0 0 0"/>
        <geometry>
          <mesh filename="package://ros2_control_demo_description/r6bot/meshes/collision/link_0.stl"/>
        </geometry>
      </collision>
      <inertial>
        <mass value="1"/>
        <inertia ixx="1.0" ixy="0.0" ixz="0.0" iyy="1.0" iyz="0.0" izz="1.0"/>
      </inertial>
    </link>
  

  
    <link name="link_1">
      <visual>
        <origin xyz="0 0 -0.182" rpy="0 0 0"/>
        <geometry>
          <mesh filename="package://ros2_control_demo_description/r6bot/meshes/visual/link_1.dae"/>
        </geometry>
      </visual>
      <collision>
        <origin xyz="0 0 -0.182" rpy="0 0 0"/>
        <geometry>
          <mesh filename="package://ros2_control_demo_description/r6bot/meshes/collision/link_1.stl"/>
        </geometry>
      </collision>
      <inertial>
        <mass value="1"/>
        <inertia ixx="1.0" ixy="0.0" ixz="0.0" iyy="1.0" iyz="0.0" izz="1.0"/>
      </inertial>
    </link>
  

  
    <link name="link_2">
      <visual>
        <origin xyz="0 0 -0.168" rpy="0 0 0"/>
        <geometry>
          <mesh filename="package://ros2_control_demo_description/r6bot/meshes/visual/link_2.dae"/>
        </geometry>
      </visual>
      <collision>
        <origin xyz="0 0 -0.168" rpy="0 0 0"/>
        <geometry>
          <mesh filename="package://ros2_control_demo_description/r6bot/meshes/collision/link_2.stl"/>
        </geometry>
      </collision>
      <inertial>
        <mass value="1"/>
        <inertia ixx="1.0" ixy="0.0" ixz="0.0" iyy="1.0" iyz="0.0" izz="1.0"/>
      </inertial>
    </link>
  

  
    <link name="link_3">
      <visual>
        <origin xyz="0 0 -0.144" rpy="0 0 0"/>
        <geometry>
          <mesh filename="package://ros2_control_demo_description/r6bot/meshes/visual/link_3.dae"/>
        </geometry>
      </visual>
      <collision>
        <origin xyz="0 0 -0.144" rpy="0 0 0"/>
        <geometry>
          <mesh filename="package://ros2_control_demo_description/r6bot/meshes/collision/link_3.stl"/>
        </geometry>
      </collision>
      <inertial>
        <mass value="1"/>
        <inertia ixx="1.0" ixy="0.0" ixz="0.0" iyy="1.0" iyz="0.0" izz="1.0"/>
      </inertial>
    </link>
  

  
    <link name="link_4">
      <visual>
        <origin xyz="0 0 0.077" rpy="0 0 0"/>
        <geometry>
          <mesh filename="package://ros2_control_demo_description/r6bot/meshes/visual/link_4.dae"/>
        </geometry>
      </visual>
      <collision>
        <origin xyz="0 0 0.077" rpy="0 0 0"/>
        <geometry>
          <mesh filename="package://ros2_control_demo_description/r6bot/meshes/collision/link_4.stl"/>
        </geometry>
      </collision>
      <inertial>
        <mass value="1"/>
        <inertia ixx="1.0" ixy="0.0" ixz="0.0" iyy="1.0" iyz="0.0" izz="1.0"/>
      </inertial>
    </link>
  

  
    <link name="link_5">
      <visual>
        <origin xyz="0 0 0.113" rpy="0 0 0"/>
        <geometry>
          <mesh filename="package://ros2_control_demo_description/r6bot/meshes/visual/link_5.dae"/>
        </geometry>
      </visual>
      <collision>
        <origin xyz="0 0 0.113" rpy="0 0 0"/>
        <geometry>
          <mesh filename="package://ros2_control_demo_description/r6bot/meshes/collision/link_5.stl"/>
        </geometry>
      </collision>
      <inertial>
        <mass value="1"/>
        <inertia ixx="1.0" ixy="0.0" ixz="0.0" iyy="1.0" iyz="0.0" izz="1.0"/>
      </inertial>
    </link>
  

  
    <link name="link_6">
      <visual>
        <origin xyz="0 0 0.086" rpy="0 0 0"/>
        <geometry>
          <mesh filename="package://ros2_control_demo_description/r6bot/meshes/visual/link_6.dae"/>
        </geometry>
      </visual>
      <collision>
        <origin xyz="0 0 0.086" rpy="0 0 0"/>
        <geometry>
          <mesh filename="package://ros2_control_demo_description/r6bot/meshes/collision/link_6.stl"/>
        </geometry>
      </collision>
      <inertial>
        <mass value="1"/>
        <inertia ixx="1.0" ixy="0.0" ixz="0.0" iyy="1.0" iyz="0.0" izz="1.0"/>
      </inertial>
    </link>
  

  <link name="ft_frame"/>
  <link name="tool0"/>

  <!-- base_joint fixes base_link to the environment -->
  <joint name="base_joint" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <!-- joints - main serial chain -->
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.244" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="1000.0" lower="-3.141592653589793" upper="3.141592653589793" velocity="2.5"/>
  </joint>

  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="-0.27 0 0.0" rpy="-1.5707963267948966 -1.5707963267948966 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit effort="1000.0" lower="-3.141592653589793" upper="3.141592653589793" velocity="2.5"/>
  </joint>

  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0.686 0 -0.27" rpy="0 3.141592653589793 4.71238898038469"/>
    <axis xyz="0 0 1"/>
    <limit effort="1000.0" lower="-3.141592653589793" upper="3.141592653589793" velocity="2.5"/>
  </joint>

  <joint name="joint_4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0.519 0 0" rpy="0 3.141592653589793 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit effort="1000.0" lower="-3.141592653589793" upper="3.141592653589793" velocity="2.5"/>
  </joint>

  <joint name="joint_5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0.0 0 0.188" rpy="1.5707963267948966 3.141592653589793 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit effort="1000.0" lower="-3.141592653589793" upper="3.141592653589793" velocity="2.5"/>
  </joint>

  <joint name="joint_6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0.0 0 0.246" rpy="0 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="1000.0" lower="-3.141592653589793" upper="3.141592653589793" velocity="2.5"/>
  </joint>

  <joint name="joint-ft_frame" type="fixed">
    <parent link="link_6"/>
    <child link="ft_frame"/>
    <origin xyz="0 0 0.086" rpy="0 0 0"/>
  </joint>

  <joint name="joint-tool" type="fixed">
    <parent link="ft_frame"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.185" rpy="0 0 0"/>
  </joint>



  
  

  


  

    <ros2_control name="r6bot" type="system">

      <hardware>
        <plugin>ros2_control_demo_example_7/RobotSystem</plugin>
      </hardware>

      <joint name="joint_1">
        <command_interface name="position">
          <param name="min">-6.283185307179586</param>
          <param name="max">6.283185307179586</param>
        </command_interface>
        <command_interface name="velocity">
          <param name="min">-3.15</param>
          <param name="max">3.15</param>
        </command_interface>
        <state_interface name="position">
          <param name="initial_value">0.0</param>
        </state_interface>
        <state_interface name="velocity"/>
      </joint>

      <joint name="joint_2">
        <command_interface name="position">
          <param name="min">-6.283185307179586</param>
          <param name="max">6.283185307179586</param>
        </command_interface>
        <command_interface name="velocity">
          <param name="min">-3.15</param>
          <param name="max">3.15</param>
        </command_interface>
        <state_interface name="position">
          <param name="initial_value">0.0</param>
        </state_interface>
        <state_interface name="velocity"/>
      </joint>

      <joint name="joint_3">
        <command_interface name="position">
          <param name="min">-3.141592653589793</param>
          <param name="max">3.141592653589793</param>
        </command_interface>
        <command_interface name="velocity">
          <param name="min">-3.15</param>
          <param name="max">3.15</param>
        </command_interface>
        <state_interface name="position">
          <param name="initial_value">0.0</param>
        </state_interface>
        <state_interface name="velocity"/>
      </joint>

      <joint name="joint_4">
        <command_interface name="position">
          <param name="min">-6.283185307179586</param>
          <param name="max">6.283185307179586</param>
        </command_interface>
        <command_interface name="velocity">
          <param name="min">-3.2</param>
          <param name="max">3.2</param>
        </command_interface>
        <state_interface name="position">
          <param name="initial_value">0.0</param>
        </state_interface>
        <state_interface name="velocity"/>
      </joint>

      <joint name="joint_5">
        <command_interface name="position">
          <param name="min">-6.283185307179586</param>
          <param name="max">6.283185307179586</param>
        </command_interface>
        <command_interface name="velocity">
          <param name="min">-3.2</param>
          <param name="max">3.2</param>
        </command_interface>
        <state_interface name="position">
          <param name="initial_value">0.0</param>
        </state_interface>
        <state_interface name="velocity"/>
      </joint>

      <joint name="joint_6">
        <command_interface name="position">
          <param name="min">-6.283185307179586</param>
          <param name="max">6.283185307179586</param>
        </command_interface>
        <command_interface name="velocity">
          <param name="min">-3.2</param>
          <param name="max">3.2</param>
        </command_interface>
        <state_interface name="position">
          <param name="initial_value">0.0</param>
        </state_interface>
        <state_interface name="velocity"/>
      </joint>

      <sensor name="tcp_fts_sensor">
        <state_interface name="force.x"/>
        <state_interface name="force.y"/>
        <state_interface name="force.z"/>
        <state_interface name="torque.x"/>
        <state_interface name="torque.y"/>
        <state_interface name="torque.z"/>
      </sensor>

    </ros2_control>

  



</robot>