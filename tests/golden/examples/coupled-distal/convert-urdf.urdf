<?xml version="1.0"?>
<!-- A finger with a coupled distal pair in the Shadow Hand's manner (capstan extension 1.1,
     docs/examples/coupled-distal.md). The knuckle j1 is driven by its own endless tendon loop
     (a rotary motor, position-controlled through the loop's elasticity). The middle joint j2 and
     the distal joint j3 share one open flexor tendon: it leaves its sheath on the proximal phalanx,
     runs over an idler on j2 and ends on a pulley fixed to the distal phalanx at j3, so it spans
     the two joints and no other. A spring on the distal joint, and a return spring on the middle
     one, set how the flexor's travel is shared between them (the Shadow Hand's J1/J2 coupling);
     its actuator sets the flexor's length through the tendon's stiffness. -->
<robot name="coupled_distal_finger" xmlns:capstan="urn:capstan:tendon:1">
  <link name="palm">
    <inertial>
      <origin xyz="-0.045 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00019625" ixy="0" ixz="0" iyy="0.000218125" iyz="0" izz="0.000383125"/>
    </inertial>
    <visual>
      <origin xyz="-0.045 0 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.085 0.025"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.045 0 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.085 0.025"/></geometry>
    </collision>
  </link>
  <link name="proximal">
    <inertial>
      <origin xyz="0.0225 0 0" rpy="0 0 0"/>
      <mass value="0.0153"/>
      <inertia ixx="5.52713e-07" ixy="0" ixz="0" iyy="2.85823e-06" iyz="0" izz="2.85823e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.0225 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0085" length="0.045"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0225 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0085" length="0.045"/></geometry>
    </collision>
  </link>
  <link name="middle">
    <inertial>
      <origin xyz="0.0125 0 0" rpy="0 0 0"/>
      <mass value="0.0085"/>
      <inertia ixx="3.07063e-07" ixy="0" ixz="0" iyy="5.9624e-07" iyz="0" izz="5.9624e-07"/>
    </inertial>
    <visual>
      <origin xyz="0.0125 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0085" length="0.025"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0125 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0085" length="0.025"/></geometry>
    </collision>
  </link>
  <link name="distal">
    <inertial>
      <origin xyz="0.013 0 0" rpy="0 0 0"/>
      <mass value="0.0089"/>
      <inertia ixx="3.21513e-07" ixy="0" ixz="0" iyy="6.62123e-07" iyz="0" izz="6.62123e-07"/>
    </inertial>
    <visual>
      <origin xyz="0.013 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0085" length="0.026"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.013 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.0085" length="0.026"/></geometry>
    </collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="palm"/>
    <child link="proximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.26" upper="1.57" effort="2" velocity="6"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="proximal"/>
    <child link="middle"/>
    <origin xyz="0.045 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.57" effort="1" velocity="6"/>
  </joint>
  <joint name="j3" type="revolute">
    <parent link="middle"/>
    <child link="distal"/>
    <origin xyz="0.025 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.57" effort="0.5" velocity="6"/>
  </joint>
  <capstan:pulley name="knuckle_pulley" joint="j1" radius="0.010" fixed_to="proximal"/>
  <capstan:pulley name="middle_idler" joint="j2" radius="0.007"/>
  <capstan:pulley name="distal_pulley" joint="j3" radius="0.005" fixed_to="distal"/>
  <capstan:tendon name="knuckle_loop" type="endless" stiffness="4000">
    <capstan:wrap pulley="knuckle_pulley" sense="+"/>
    <capstan:actuator name="knuckle_motor" control="position" max_torque="0.4"/>
  </capstan:tendon>
  <capstan:tendon name="j0_flexor" type="open" stiffness="2000">
    <capstan:wrap pulley="middle_idler" sense="+"/>
    <capstan:wrap pulley="distal_pulley" sense="+"/>
    <capstan:actuator name="j0_motor" control="position" max_tension="10"/>
  </capstan:tendon>
  <capstan:spring joint="j2" stiffness="0.04" rest="0.1"/>
  <capstan:spring joint="j3" stiffness="0.02" rest="0.1"/>
  <ros2_control name="coupled_distal_finger_tendons" type="system">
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
    <joint name="j3">
      <command_interface name="position"/>
      <state_interface name="position"/>
    </joint>
    <transmission name="knuckle_motor_transmission">
      <plugin>transmission_interface/SimpleTransmission</plugin>
      <actuator name="knuckle_motor" role="actuator1"/>
      <joint name="j1" role="joint1">
        <mechanical_reduction>1</mechanical_reduction>
      </joint>
    </transmission>
    <transmission name="j0_motor_transmission">
      <plugin>capstan/CoupledTransmission</plugin>
      <actuator name="j0_motor" role="actuator1"/>
      <joint name="j2" role="joint1"/>
      <joint name="j3" role="joint2"/>
      <param name="rows">1</param>
      <param name="cols">2</param>
      <param name="matrix">1 0.7142857142857143</param>
      <param name="inverse">0.6621621621621624 0.472972972972973</param>
    </transmission>
  </ros2_control>
  <gazebo reference="j2">
    <springStiffness>0.04</springStiffness>
    <springReference>0.1</springReference>
  </gazebo>
  <gazebo reference="j3">
    <springStiffness>0.02</springStiffness>
    <springReference>0.1</springReference>
  </gazebo>
</robot>
