<?xml version="1.0"?>
<robot name="r" xmlns:capstan="urn:capstan:tendon:1">
  <link name="base"/>
  <link name="l1"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
  <link name="l2"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
  <joint name="j1" type="continuous">
    <parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="j2" type="continuous">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0.1 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <capstan:pulley name="p1" joint="j1" radius="0.01"/>
  <capstan:pulley name="p2" joint="j2" radius="0.01" fixed_to="l2"/>
  <capstan:pulley name="p3" joint="j2" radius="0.01" fixed_to="l2"/>
  <capstan:tendon name="a" type="endless">
    <capstan:wrap pulley="p1" sense="+"/>
    <capstan:wrap pulley="p2" sense="+"/>
  </capstan:tendon>
  <capstan:tendon name="b" type="endless">
    <capstan:wrap pulley="p1" sense="+"/>
    <capstan:wrap pulley="p3" sense="+"/>
  </capstan:tendon>
  <ros2_control name="r_tendons" type="system">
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
    <transmission name="a_actuator_b_actuator_transmission">
      <plugin>capstan/CoupledTransmission</plugin>
      <actuator name="a_actuator" role="actuator1"/>
      <actuator name="b_actuator" role="actuator2"/>
      <joint name="j1" role="joint1"/>
      <joint name="j2" role="joint2"/>
      <param name="rows">2</param>
      <param name="cols">2</param>
      <param name="matrix">1 1 1 1</param>
      <param name="inverse">0.25 0.25000000000000006 0.24999999999999994 0.25000000000000006</param>
    </transmission>
  </ros2_control>
</robot>
