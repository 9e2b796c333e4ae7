<?xml version="1.0"?>
<!-- T024: a bar welded to the base crosses the straight path of t from p1 to p2 (carrier l1): the tendon would run through it (one open tendon for two joints: T014 too). -->
<robot name="clearance" xmlns:capstan="urn:capstan:tendon:1">
  <link name="base"/>
  <link name="l1"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="l2"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/><origin xyz="0.1 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="bar">
    <collision><origin xyz="0.05 0 0"/><geometry><box size="0.01 0.05 0.04"/></geometry></collision>
  </link>
  <joint name="weld" type="fixed"><parent link="base"/><child link="bar"/></joint>
  <capstan:pulley name="p1" joint="j1" radius="0.01"/>
  <capstan:pulley name="p2" joint="j2" radius="0.01" fixed_to="l2"/>
  <capstan:tendon name="t" type="open">
    <capstan:wrap pulley="p1" sense="+"/>
    <capstan:wrap pulley="p2" sense="+"/>
  </capstan:tendon>
  <ros2_control name="clearance_tendons" type="system">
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
    <transmission name="t_actuator_transmission">
      <plugin>capstan/CoupledTransmission</plugin>
      <actuator name="t_actuator" role="actuator1"/>
      <joint name="j1" role="joint1"/>
      <joint name="j2" role="joint2"/>
      <param name="rows">1</param>
      <param name="cols">2</param>
      <param name="matrix">1 1</param>
      <param name="inverse">0.4999999999999999 0.5000000000000001</param>
    </transmission>
  </ros2_control>
</robot>
