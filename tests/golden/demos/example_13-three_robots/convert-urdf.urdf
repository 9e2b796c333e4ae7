<!-- Multi-robot example --><robot name="multi_robot_example">
  
  

  
  

  
  

  



  
  

  



  
  

  <material name="black">
    <color rgba="0.0 0.0 0.0 1.0"/>
  </material>

  <material name="blue">
    <color rgba="0.0 0.0 0.8 1.0"/>
  </material>

  <material name="green">
    <color rgba="0.0 0.8 0.0 1.0"/>
  </material>

  <material name="grey">
    <color rgba="0.2 0.2 0.2 1.0"/>
  </material>

  <material name="orange">
    <color rgba="1.0 0.4235294117647059 0.0392156862745098 1.0"/>
  </material>

  <material name="brown">
    <color rgba="0.8705882352941177 0.8117647058823529 0.7647058823529411 1.0"/>
  </material>

  <material name="red">
    <color rgba="0.8 0.0 0.0 1.0"/>
  </material>

  <material name="yellow">
    <color rgba="1.0 1.0 0.0 1.0"/>
  </material>

  <material name="white">
    <color rgba="1.0 1.0 1.0 1.0"/>
  </material>



  
  

  



  
  

  



  
  

  



  
  

  



  <!-- Used for fixing robot -->
  <link name="world"/>

  

  
   
   
   
   
   
   <!-- Space btw top of beam and the each joint -->

  <joint name="rrbot_base_joint" type="fixed">
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <parent link="world"/>
    <child link="rrbot_base_link"/>
  </joint>

  <!-- Base Link -->
  <link name="rrbot_base_link">
    <collision>
      <origin xyz="0 0 1.0" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 0.1 2"/>
      </geometry>
    </collision>

    <visual>
      <origin xyz="0 0 1.0" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 0.1 2"/>
      </geometry>
      <material name="orange"/>
    </visual>

    <inertial>
      <origin xyz="0 0 1.0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.3341666666666666" ixy="0.0" ixz="0.0" iyy="0.3341666666666666" iyz="0.0" izz="0.001666666666666667"/>
    </inertial>
  </link>

  <joint name="rrbot_joint1" type="continuous">
    <parent link="rrbot_base_link"/>
    <child link="rrbot_link1"/>
    <origin xyz="0 0.1 1.95" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.7"/>
    <limit effort="100" velocity="1.0"/>
  </joint>

  <!-- Middle Link -->
  <link name="rrbot_link1">
    <collision>
      <origin xyz="0 0 0.45" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 0.1 1"/>
      </geometry>
    </collision>

    <visual>
      <origin xyz="0 0 0.45" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 0.1 1"/>
      </geometry>
      <material name="yellow"/>
    </visual>

    <inertial>
      <origin xyz="0 0 0.45" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.08416666666666667" ixy="0.0" ixz="0.0" iyy="0.08416666666666667" iyz="0.0" izz="0.001666666666666667"/>
    </inertial>
  </link>

  <joint name="rrbot_joint2" type="continuous">
    <parent link="rrbot_link1"/>
    <child link="rrbot_link2"/>
    <origin xyz="0 0.1 0.9" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.7"/>
    <limit effort="100" velocity="1.0"/>
  </joint>

  <!-- Top Link -->
  <link name="rrbot_link2">
    <collision>
      <origin xyz="0 0 0.45" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 0.1 1"/>
      </geometry>
    </collision>

    <visual>
      <origin xyz="0 0 0.45" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 0.1 1"/>
      </geometry>
      <material name="orange"/>
    </visual>

    <inertial>
      <origin xyz="0 0 0.45" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.08416666666666667" ixy="0.0" ixz="0.0" iyy="0.08416666666666667" iyz="0.0" izz="0.001666666666666667"/>
    </inertial>
  </link>

  <joint name="rrbot_tool_joint" type="fixed">
    <origin xyz="0 0 1" rpy="0 0 0"/>
    <parent link="rrbot_link2"/>
    <child link="rrbot_tool_link"/>
  </joint>

  <!-- Tool Link -->
  <link name="rrbot_tool_link">
  </link>

  

  

    <ros2_control name="RRBotSystemPositionOnly" type="system">

      <hardware>
        
        
          <plugin>ros2_control_demo_example_5/RRBotSystemPositionOnlyHardware</plugin>
          <param name="example_param_hw_start_duration_sec">0.0</param>
          <param name="example_param_hw_stop_duration_sec">3.0</param>
          <param name="example_param_hw_slowdown">2.0</param>
        
      </hardware>

      <joint name="rrbot_joint1">
        <command_interface name="position">
          <param name="min">-1</param>
          <param name="max">1</param>
        </command_interface>
        <state_interface name="position"/>
      </joint>
      <joint name="rrbot_joint2">
        <command_interface name="position">
          <param name="min">-1</param>
          <param name="max">1</param>
        </command_interface>
        <state_interface name="position"/>
      </joint>
    </ros2_control>

  

  

    <ros2_control name="ExternalRRBotFTSensor" type="sensor">
      <hardware>
        
        
          <plugin>ros2_control_demo_example_5/ExternalRRBotForceTorqueSensorHardware</plugin>
          <param name="example_param_hw_start_duration_sec">0.0</param>
          <param name="example_param_hw_stop_duration_sec">3.0</param>
          <param name="example_param_max_sensor_change">5.0</param>
        
      </hardware>

      <sensor name="rrbot_tcp_fts_sensor">
        <state_interface name="force.x"/>
        <state_interface name="force.y"/>
        <state_interface name="force.z"/>
        <state_interface name="torque.x"/>
        <state_interface name="torque.y"/>
        <state_interface name="torque.z"/>
        <param name="frame_id">tool_link</param>
        <param name="fx_range">100</param>
        <param name="fy_range">100</param>
        <param name="fz_range">100</param>
        <param name="tx_range">15</param>
        <param name="ty_range">15</param>
        <param name="tz_range">15</param>
      </sensor>
    </ros2_control>
  

  

  
   
   
   
   
   
   <!-- Space btw top of beam and the each joint -->

  <joint name="rrbot_with_sensor_base_joint" type="fixed">
    <origin xyz="-1 0 0" rpy="0 0 0"/>
    <parent link="world"/>
    <child link="rrbot_with_sensor_base_link"/>
  </joint>

  <!-- Base Link -->
  <link name="rrbot_with_sensor_base_link">
    <collision>
      <origin xyz="0 0 1.0" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 0.1 2"/>
      </geometry>
    </collision>

    <visual>
      <origin xyz="0 0 1.0" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 0.1 2"/>
      </geometry>
      <material name="orange"/>
    </visual>

    <inertial>
      <origin xyz="0 0 1.0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.3341666666666666" ixy="0.0" ixz="0.0" iyy="0.3341666666666666" iyz="0.0" izz="0.001666666666666667"/>
    </inertial>
  </link>

  <joint name="rrbot_with_sensor_joint1" type="continuous">
    <parent link="rrbot_with_sensor_base_link"/>
    <child link="rrbot_with_sensor_link1"/>
    <origin xyz="0 0.1 1.95" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.7"/>
    <limit effort="100" velocity="1.0"/>
  </joint>

  <!-- Middle Link -->
  <link name="rrbot_with_sensor_link1">
    <collision>
      <origin xyz="0 0 0.45" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 0.1 1"/>
      </geometry>
    </collision>

    <visual>
      <origin xyz="0 0 0.45" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 0.1 1"/>
      </geometry>
      <material name="yellow"/>
    </visual>

    <inertial>
      <origin xyz="0 0 0.45" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.08416666666666667" ixy="0.0" ixz="0.0" iyy="0.08416666666666667" iyz="0.0" izz="0.001666666666666667"/>
    </inertial>
  </link>

  <joint name="rrbot_with_sensor_joint2" type="continuous">
    <parent link="rrbot_with_sensor_link1"/>
    <child link="rrbot_with_sensor_link2"/>
    <origin xyz="0 0.1 0.9" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.7"/>
    <limit effort="100" velocity="1.0"/>
  </joint>

  <!-- Top Link -->
  <link name="rrbot_with_sensor_link2">
    <collision>
      <origin xyz="0 0 0.45" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 0.1 1"/>
      </geometry>
    </collision>

    <visual>
      <origin xyz="0 0 0.45" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 0.1 1"/>
      </geometry>
      <material name="orange"/>
    </visual>

    <inertial>
      <origin xyz="0 0 0.45" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.08416666666666667" ixy="0.0" ixz="0.0" iyy="0.08416666666666667" iyz="0.0" izz="0.001666666666666667"/>
    </inertial>
  </link>

  <joint name="rrbot_with_sensor_tool_joint" type="fixed">
    <origin xyz="0 0 1" rpy="0 0 0"/>
    <parent link="rrbot_with_sensor_link2"/>
    <child link="rrbot_with_sensor_tool_link"/>
  </joint>

  <!-- Tool Link -->
  <link name="rrbot_with_sensor_tool_link">
  </link>

  

  

    <ros2_control name="RRBotSystemWithSensor" type="system">

      <hardware>
        
        
          <plugin>ros2_control_demo_example_4/RRBotSystemWithSensorHardware</plugin>
          <param name="example_param_hw_start_duration_sec">0.0</param>
          <param name="example_param_hw_stop_duration_sec">3.0</param>
          <param name="example_param_hw_slowdown">2.0</param>
          <param name="example_param_max_sensor_change">5.0</param>
        
      </hardware>

      <joint name="rrbot_with_sensor_joint1">
        <command_interface name="position">
          <param name="min">-1</param>
          <param name="max">1</param>
        </command_interface>
        <state_interface name="position"/>
      </joint>
      <joint name="rrbot_with_sensor_joint2">
        <command_interface name="position">
          <param name="min">-1</param>
          <param name="max">1</param>
        </command_interface>
        <state_interface name="position"/>
      </joint>
      <sensor name="rrbot_with_sensor_tcp_fts_sensor">
        <state_interface name="force.x"/>
        <state_interface name="torque.z"/>
        <param name="frame_id">tool_link</param>
        <param name="fx_range">100</param>
        <param name="tz_range">15</param>
      </sensor>
    </ros2_control>

  

  

  
   
   
   
   
   
   
   
   <!-- Space btw top of beam and the each joint -->

  <joint name="threedofbot_base_joint" type="fixed">
    <origin xyz="0 1 0" rpy="0 0 0"/>
    <parent link="world"/>
    <child link="threedofbot_base_link"/>
  </joint>

  <!-- Base Link -->
  <link name="threedofbot_base_link">
    <collision>
      <origin xyz="0 0 1.0" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 0.1 2"/>
      </geometry>
    </collision>

    <visual>
      <origin xyz="0 0 1.0" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 0.1 2"/>
      </geometry>
      <material name="orange"/>
    </visual>

    <inertial>
      <origin xyz="0 0 1.0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.3341666666666666" ixy="0.0" ixz="0.0" iyy="0.3341666666666666" iyz="0.0" izz="0.001666666666666667"/>
      </inertial>
    </link>

    <joint name="threedofbot_joint1" type="continuous">
      <parent link="threedofbot_base_link"/>
      <child link="threedofbot_link1"/>
      <origin xyz="0 0.1 1.95" rpy="0 0 0"/>
      <axis xyz="0 1 0"/>
      <dynamics damping="0.7"/>
    </joint>

    <!-- Middle Link -->
    <link name="threedofbot_link1">
      <collision>
        <origin xyz="0 0 0.2" rpy="0 0 0"/>
        <geometry>
          <box size="0.1 0.1 0.5"/>
        </geometry>
      </collision>

      <visual>
        <origin xyz="0 0 0.2" rpy="0 0 0"/>
        <geometry>
          <box size="0.1 0.1 0.5"/>
        </geometry>
        <material name="yellow"/>
      </visual>

      <inertial>
        <origin xyz="0 0 0.2" rpy="0 0 0"/>
        <mass value="1"/>
        <inertia ixx="0.021666666666666667" ixy="0.0" ixz="0.0" iyy="0.021666666666666667" iyz="0.0" izz="0.001666666666666667"/>
        </inertial>
      </link>

      <joint name="threedofbot_joint2" type="continuous">
        <parent link="threedofbot_link1"/>
        <child link="threedofbot_link2"/>
        <origin xyz="0 0.1 0.4" rpy="0 0 0"/>
        <axis xyz="0 1 0"/>
        <dynamics damping="0.7"/>
      </joint>

      <!-- Middle Link -->
      <link name="threedofbot_link2">
        <collision>
          <origin xyz="0 0 0.2" rpy="0 0 0"/>
          <geometry>
            <box size="0.1 0.1 0.5"/>
          </geometry>
        </collision>

        <visual>
          <origin xyz="0 0 0.2" rpy="0 0 0"/>
          <geometry>
            <box size="0.1 0.1 0.5"/>
          </geometry>
          <material name="orange"/>
        </visual>

        <inertial>
          <origin xyz="0 0 0.2" rpy="0 0 0"/>
          <mass value="1"/>
          <inertia ixx="0.021666666666666667" ixy="0.0" ixz="0.0" iyy="0.021666666666666667" iyz="0.0" izz="0.001666666666666667"/>
          </inertial>
        </link>

        <joint name="threedofbot_joint3" type="continuous">
          <parent link="threedofbot_link2"/>
          <child link="threedofbot_link3"/>
          <origin xyz="0 0.1 0.4" rpy="0 0 0"/>
          <axis xyz="0 1 0"/>
          <dynamics damping="0.7"/>
        </joint>

        <!-- Top Link -->
        <link name="threedofbot_link3">
          <collision>
            <origin xyz="0 0 0.45" rpy="0 0 0"/>
            <geometry>
              <box size="0.1 0.1 1"/>
            </geometry>
          </collision>

          <visual>
            <origin xyz="0 0 0.45" rpy="0 0 0"/>
            <geometry>
              <box size="0.1 0.1 1"/>
            </geometry>
            <material name="yellow"/>
          </visual>

          <inertial>
            <origin xyz="0 0 0.45" rpy="0 0 0"/>
            <mass value="1"/>
            <inertia ixx="0.08416666666666667" ixy="0.0" ixz="0.0" iyy="0.08416666666666667" iyz="0.0" izz="0.001666666666666667"/>
            </inertial>
          </link>

        <joint name="threedofbot_tool_joint" type="fixed">
          <origin xyz="0 0 1" rpy="0 0 0"/>
          <parent link="threedofbot_link3"/>
          <child link="threedofbot_tool_link"/>
        </joint>

        <!-- Tool Link -->
        <link name="threedofbot_tool_link">
        </link>

  

  

    <ros2_control name="FakeThreeDofBot" type="system">
      <hardware>
        <plugin>mock_components/GenericSystem</plugin>
      </hardware>

      <joint name="threedofbot_joint1">
        <command_interface name="position">
          <param name="min">-1</param>
          <param name="max">1</param>
        </command_interface>
        <state_interface name="position"/>
        <command_interface name="pid_gain"/>
        <state_interface name="pid_gain"/>
      </joint>
      <joint name="threedofbot_joint2">
        <command_interface name="position">
          <param name="min">-1</param>
          <param name="max">1</param>
        </command_interface>
        <state_interface name="position"/>
        <command_interface name="pid_gain"/>
        <state_interface name="pid_gain"/>
      </joint>
      <joint name="threedofbot_joint3">
        <command_interface name="position">
          <param name="min">-1</param>
          <param name="max">1</param>
        </command_interface>
        <state_interface name="position"/>
        <command_interface name="pid_gain"/>
        <state_interface name="pid_gain"/>
      </joint>
    </ros2_control>

  



</robot>