<?xml version="1.0"?>
<robot name="r" xmlns:capstan="urn:capstan:tendon:1">
  <link name="base"/>
  <link name="l1"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
  <joint name="j1" type="continuous">
    <parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
  </joint>
  <capstan:pulley name="p1" joint="j1" radius="0.01" fixed_to="l1"/>
  <link name="l2"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
  <joint name="j2" type="continuous">
    <parent link="l1"/><child link="l2"/><origin xyz="0.1 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <capstan:spring joint="j2" stiffness="0.5"/>
  <capstan:tendon name="t" type="open">
    <capstan:wrap pulley="p1" sense="+"/>
  </capstan:tendon>
  <ros2_control name="r_tendons" type="system">
    <hardware>
      <plugin>mock_components/GenericSystem</plugin>
    </hardware>
    <joint name="j1">
      <command_interface name="position"/>
      <state_interface name="position"/>
    </joint>
    <transmission name="t_actuator_transmission">
      <plugin>transmission_interface/SimpleTransmission</plugin>
      <actuator name="t_actuator" role="actuator1"/>
      <joint name="j1" role="joint1">
        <mechanical_reduction>1</mechanical_reduction>
      </joint>
    </transmission>
  </ros2_control>
  <gazebo reference="j2">
    <springStiffness>0.5</springStiffness>
    <springReference>0</springReference>
  </gazebo>
</robot>
