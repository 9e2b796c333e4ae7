<?xml version="1.0"?>
<!-- An underactuated two-phalanx finger (capstan extension 1.1, docs/examples/underactuated-finger.md):
     one open flexor tendon, pulled by a force-controlled motor, runs over an idler on the knuckle
     joint j1 and ends on a pulley fixed to the distal phalanx at j2. Two torsion springs open the
     finger again. One input for two joints: the springs set how the flexion is shared. -->
<robot name="underactuated_finger" xmlns:capstan="urn:capstan:tendon:1">
  <link name="palm">
    <inertial>
      <origin xyz="-0.045 0 0" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.000146354" ixy="0" ixz="0" iyy="0.000181771" iyz="0" izz="0.000302083"/>
    </inertial>
    <visual>
      <origin xyz="-0.045 0 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.08 0.025"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.045 0 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.08 0.025"/></geometry>
    </collision>
  </link>
  <link name="proximal">
    <inertial>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <mass value="0.0151"/>
      <inertia ixx="4.832e-07" ixy="0" ixz="0" iyy="3.38743e-06" iyz="0" izz="3.38743e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.008" length="0.05"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.025 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.008" length="0.05"/></geometry>
    </collision>
  </link>
  <link name="distal">
    <inertial>
      <origin xyz="0.0175 0 0" rpy="0 0 0"/>
      <mass value="0.0106"/>
      <inertia ixx="3.392e-07" ixy="0" ixz="0" iyy="1.25168e-06" iyz="0" izz="1.25168e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.0175 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.008" length="0.035"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0175 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.008" length="0.035"/></geometry>
    </collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="palm"/>
    <child link="proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="2" velocity="6"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="proximal"/>
    <child link="distal"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="1" velocity="6"/>
  </joint>
  <capstan:pulley name="knuckle_idler" joint="j1" radius="0.009"/>
  <capstan:pulley name="distal_pulley" joint="j2" radius="0.006" fixed_to="distal"/>
  <capstan:tendon name="flexor" type="open">
    <capstan:wrap pulley="knuckle_idler" sense="+"/>
    <capstan:wrap pulley="distal_pulley" sense="+"/>
    <capstan:actuator name="flexor_motor" control="force" max_tension="7"/>
  </capstan:tendon>
  <capstan:spring joint="j1" stiffness="0.06" rest="0"/>
  <capstan:spring joint="j2" stiffness="0.03" rest="0"/>
  <ros2_control name="underactuated_finger_tendons" type="system">
    <hardware>
      <plugin>mock_components/GenericSystem</plugin>
    </hardware>
    <joint name="j1">
      <command_interface name="position"/>
      <state_interface name="position"/>
    </joint>
    <joint name="j2">
      <command_interface name="position"/>
      <state_interface name="position"/>
    </joint>
    <transmission name="flexor_motor_transmission">
      <plugin>capstan/CoupledTransmission</plugin>
      <actuator name="flexor_motor" role="actuator1"/>
      <joint name="j1" role="joint1"/>
      <joint name="j2" role="joint2"/>
      <param name="rows">1</param>
      <param name="cols">2</param>
      <param name="matrix">1 0.6666666666666667</param>
      <param name="inverse">0.6923076923076925 0.4615384615384618</param>
    </transmission>
  </ros2_control>
  <gazebo reference="j1">
    <springStiffness>0.06</springStiffness>
    <springReference>0</springReference>
  </gazebo>
  <gazebo reference="j2">
    <springStiffness>0.03</springStiffness>
    <springReference>0</springReference>
  </gazebo>
</robot>
