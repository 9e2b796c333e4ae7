<?xml version="1.0"?>
<!-- Tsai & Lee 1988, Example 3 (Fig. 7): six-DOF manipulator, link 1 driven, pulleys 2-6 fixed to links 2-6, idlers 7-21, five endless tendons routed to reproduce the signs of Eq. 31; radii equal per axis as for Eq. 32. -->
<robot name="six_dof" xmlns:capstan="urn:capstan:tendon:1">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000132292" ixy="0" ixz="0" iyy="0.000132292" iyz="0" izz="5.625e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.05"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.05"/></geometry>
    </collision>
  </link>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.000177917" ixy="0" ixz="0" iyy="0.000177917" iyz="0" izz="2.25e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.1"/></geometry>
    </collision>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.125 0 0" rpy="0 1.5707963267948966 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.00105292" ixy="0" ixz="0" iyy="0.00105292" iyz="0" izz="2.25e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.125 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.25"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.125 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.25"/></geometry>
    </collision>
  </link>
  <link name="link3">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.000677917" ixy="0" ixz="0" iyy="0.000677917" iyz="0" izz="2.25e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.2"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.2"/></geometry>
    </collision>
  </link>
  <link name="link4">
    <inertial>
      <origin xyz="0.025 0 0" rpy="0 1.5707963267948966 0"/>
      <mass value="0.2"/>
      <inertia ixx="5.29167e-05" ixy="0" ixz="0" iyy="5.29167e-05" iyz="0" izz="2.25e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.05"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.025 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.05"/></geometry>
    </collision>
  </link>
  <link name="link5">
    <inertial>
      <origin xyz="0.025 0 0" rpy="0 1.5707963267948966 0"/>
      <mass value="0.2"/>
      <inertia ixx="5.29167e-05" ixy="0" ixz="0" iyy="5.29167e-05" iyz="0" izz="2.25e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.05"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.025 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.05"/></geometry>
    </collision>
  </link>
  <link name="link6">
    <inertial>
      <origin xyz="0.015 0 0" rpy="0 1.5707963267948966 0"/>
      <mass value="0.2"/>
      <inertia ixx="2.625e-05" ixy="0" ixz="0" iyy="2.625e-05" iyz="0" izz="2.25e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.015 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.03"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.015 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.03"/></geometry>
    </collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="5" velocity="2"/>
  </joint>
  <!-- j2 bends to 1.3, not 1.5 as in examples/: at 1.5 link2 folds down beside link1 and its collision cylinder lies inside the base's (so do the tendons routed in it, T024). -->
  <joint name="j2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.3" effort="5" velocity="2"/>
  </joint>
  <joint name="j3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="5" velocity="2"/>
  </joint>
  <joint name="j4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.5" effort="5" velocity="2"/>
  </joint>
  <joint name="j5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="5" velocity="2"/>
  </joint>
  <joint name="j6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.5" effort="5" velocity="2"/>
  </joint>
  <capstan:drive joint="j1" name="m1"/>
  <capstan:pulley name="p2" joint="j2" radius="0.0113" fixed_to="link2"/>
  <capstan:pulley name="p3" joint="j3" radius="0.0097" fixed_to="link3"/>
  <capstan:pulley name="p4" joint="j4" radius="0.0083" fixed_to="link4"/>
  <capstan:pulley name="p5" joint="j5" radius="0.0071" fixed_to="link5"/>
  <capstan:pulley name="p6" joint="j6" radius="0.0059" fixed_to="link6"/>
  <capstan:pulley name="p7" joint="j1" radius="0.0131"/>
  <capstan:pulley name="p8" joint="j1" radius="0.0131"/>
  <capstan:pulley name="p9" joint="j1" radius="0.0131"/>
  <capstan:pulley name="p10" joint="j1" radius="0.0131"/>
  <capstan:pulley name="p11" joint="j1" radius="0.0131"/>
  <capstan:pulley name="p12" joint="j2" radius="0.0113"/>
  <capstan:pulley name="p13" joint="j2" radius="0.0113"/>
  <capstan:pulley name="p14" joint="j2" radius="0.0113"/>
  <capstan:pulley name="p15" joint="j2" radius="0.0113"/>
  <capstan:pulley name="p16" joint="j3" radius="0.0097"/>
  <capstan:pulley name="p17" joint="j3" radius="0.0097"/>
  <capstan:pulley name="p18" joint="j3" radius="0.0097"/>
  <capstan:pulley name="p19" joint="j4" radius="0.0083"/>
  <capstan:pulley name="p20" joint="j4" radius="0.0083"/>
  <capstan:pulley name="p21" joint="j5" radius="0.0071"/>
  <capstan:tendon name="t7" type="endless">
    <capstan:wrap pulley="p7" sense="+"/>
    <capstan:via link="link1" xyz="0.03 0 0"/>
    <capstan:via link="link1" xyz="0.03 0 0.1"/>
    <capstan:wrap pulley="p2" sense="+"/>
    <capstan:actuator name="m7"/>
  </capstan:tendon>
  <capstan:tendon name="t8" type="endless">
    <capstan:wrap pulley="p8" sense="+"/>
    <capstan:via link="link1" xyz="0.03 0 0"/>
    <capstan:via link="link1" xyz="-0.03 0 0.1"/>
    <capstan:wrap pulley="p12" sense="+"/>
    <capstan:wrap pulley="p3" sense="+"/>
    <capstan:actuator name="m8"/>
  </capstan:tendon>
  <capstan:tendon name="t9" type="endless">
    <capstan:wrap pulley="p9" sense="+"/>
    <capstan:via link="link1" xyz="0.03 0 0"/>
    <capstan:via link="link1" xyz="-0.03 0 0.1"/>
    <capstan:wrap pulley="p13" sense="+"/>
    <capstan:wrap pulley="p16" sense="+"/>
    <capstan:via link="link3" xyz="0.03 0 0"/>
    <capstan:via link="link3" xyz="0.2 0.03 0"/>
    <capstan:wrap pulley="p4" sense="+"/>
    <capstan:actuator name="m9"/>
  </capstan:tendon>
  <capstan:tendon name="t10" type="endless">
    <capstan:wrap pulley="p10" sense="+"/>
    <capstan:via link="link1" xyz="0.03 0 0"/>
    <capstan:via link="link1" xyz="-0.03 0 0.1"/>
    <capstan:wrap pulley="p14" sense="+"/>
    <capstan:wrap pulley="p17" sense="+"/>
    <capstan:via link="link3" xyz="0.03 0 0"/>
    <capstan:via link="link3" xyz="0.2 0.03 0"/>
    <capstan:wrap pulley="p19" sense="-"/>
    <capstan:via link="link4" xyz="0 -0.03 0"/>
    <capstan:via link="link4" xyz="0.08 0 0"/>
    <capstan:wrap pulley="p5" sense="-"/>
    <capstan:actuator name="m10"/>
  </capstan:tendon>
  <capstan:tendon name="t11" type="endless">
    <capstan:wrap pulley="p11" sense="+"/>
    <capstan:via link="link1" xyz="0.03 0 0"/>
    <capstan:via link="link1" xyz="-0.03 0 0.1"/>
    <capstan:wrap pulley="p15" sense="+"/>
    <capstan:wrap pulley="p18" sense="-"/>
    <capstan:via link="link3" xyz="0.03 0 0"/>
    <capstan:via link="link3" xyz="0.2 0.03 0"/>
    <capstan:wrap pulley="p20" sense="-"/>
    <capstan:via link="link4" xyz="0 -0.03 0"/>
    <capstan:via link="link4" xyz="0.08 0 0"/>
    <capstan:wrap pulley="p21" sense="-"/>
    <capstan:via link="link5" xyz="-0.03 0 0"/>
    <capstan:via link="link5" xyz="0.05 0.03 0"/>
    <capstan:wrap pulley="p6" sense="+"/>
    <capstan:actuator name="m11"/>
  </capstan:tendon>
</robot>
