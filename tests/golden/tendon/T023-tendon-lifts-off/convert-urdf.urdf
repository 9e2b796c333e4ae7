<?xml version="1.0"?>
<!-- T023: the via points route t over p1 and p2; the limits of j1 span 6 rad, but a wrap keeps contact over less than π (one open tendon: T014 too). -->
<robot name="lifts_off" xmlns:capstan="urn:capstan:tendon:1">
  <link name="base"/>
  <link name="l1"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <link name="l2"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/><origin xyz="0.1 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <capstan:pulley name="p1" joint="j1" radius="0.01"/>
  <capstan:pulley name="p2" joint="j2" radius="0.01" fixed_to="l2"/>
  <capstan:tendon name="t" type="open">
    <capstan:wrap pulley="p1" sense="+"/>
    <capstan:via link="l1" xyz="0.05 0.03 0"/>
    <capstan:via link="l1" xyz="0.05 0 0.03"/>
    <capstan:wrap pulley="p2" sense="+"/>
  </capstan:tendon>
  <ros2_control name="lifts_off_tendons" type="system">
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
