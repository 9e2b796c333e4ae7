<?xml version="1.0"?>
<!-- capstan test robot: a passive tendon couples j3 to j2 (R_a θ2 + R_b θ3 = 0); j1 and j2 are driven directly. -->
<robot name="passive" xmlns:capstan="urn:capstan:tendon:1">
  <link name="base"/>
  <link name="l1"><inertial><origin xyz="0.05 0 0"/><mass value="0.3"/>
    <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>
    <visual><origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.01" length="0.1"/></geometry></visual></link>
  <link name="l2"><inertial><origin xyz="0.05 0 0"/><mass value="0.3"/>
    <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>
    <visual><origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.01" length="0.1"/></geometry></visual></link>
  <link name="l3"><inertial><origin xyz="0.05 0 0"/><mass value="0.2"/>
    <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>
    <visual><origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.01" length="0.1"/></geometry></visual></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1000" velocity="5"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.1 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1000" velocity="5"/></joint>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/>
    <origin xyz="0.1 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1000" velocity="5"/></joint>
  <capstan:drive joint="j1" name="m1"/>
  <capstan:drive joint="j2" name="m2"/>
  <capstan:pulley name="pa" joint="j2" radius="0.012" fixed_to="l1" width="0.004"/>
  <capstan:pulley name="pb" joint="j3" radius="0.008" fixed_to="l3" width="0.004" offset="0.01"/>
  <capstan:tendon name="coupler" type="endless">
    <capstan:wrap pulley="pa" sense="+"/>
    <capstan:wrap pulley="pb" sense="+"/>
  </capstan:tendon>
</robot>
