<?xml version="1.0"?>
<!-- Tsai & Lee 1988, Example 2 (Fig. 6): the Stanford/JPL finger, four open tendons; z1 is perpendicular to z2, z2 parallel to z3 (spec section 4). -->
<!-- tsai-lee-finger-routed.urdf with the idler p8 modelled as a CAD body (capstan:pulley link="p8_body"): hung from link1 on j2's axis pointing the other way, so its senses are written flipped (issue 16 part 1: link pulleys routed). -->
<robot name="finger" xmlns:capstan="urn:capstan:tendon:1">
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
  <link name="link3">
    <inertial>
      <origin xyz="0.075 0 0" rpy="0 1.5707963267948966 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.00038625" ixy="0" ixz="0" iyy="0.00038625" iyz="0" izz="2.25e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.075 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.15"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.075 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.15"/></geometry>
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
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="5" velocity="2"/>
  </joint>
  <link name="p8_body">
    <inertial><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
  </link>
  <joint name="p8_joint" type="continuous">
    <parent link="link1"/><child link="p8_body"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 -1 0"/>
  </joint>
  <capstan:pulley name="p4" joint="j1" radius="0.010"/>
  <capstan:pulley name="p5" joint="j1" radius="0.010"/>
  <capstan:pulley name="p6" joint="j1" radius="0.010"/>
  <capstan:pulley name="p7" joint="j1" radius="0.010"/>
  <capstan:pulley name="p2" joint="j2" radius="0.008" fixed_to="link2"/>
  <capstan:pulley name="p8" link="p8_body" radius="0.008"/>
  <capstan:pulley name="p3" joint="j3" radius="0.006" fixed_to="link3"/>
  <capstan:tendon name="t1" type="open">
    <capstan:wrap pulley="p4" sense="+"/>
    <capstan:via link="link1" xyz="0.03 0 0"/>
    <capstan:via link="link1" xyz="0.03 0 0.1"/>
    <capstan:wrap pulley="p2" sense="+"/>
    <capstan:actuator name="m1" max_tension="40"/>
  </capstan:tendon>
  <capstan:tendon name="t2" type="open">
    <capstan:wrap pulley="p5" sense="+"/>
    <capstan:via link="link1" xyz="0.03 0 0"/>
    <capstan:via link="link1" xyz="0.03 0 0.1"/>
    <capstan:wrap pulley="p2" sense="-"/>
    <capstan:actuator name="m2" max_tension="40"/>
  </capstan:tendon>
  <capstan:tendon name="t3" type="open">
    <capstan:wrap pulley="p6" sense="-"/>
    <capstan:via link="link1" xyz="0.03 0 0"/>
    <capstan:via link="link1" xyz="-0.03 0 0.1"/>
    <capstan:wrap pulley="p8" sense="-"/>
    <capstan:wrap pulley="p3" sense="+"/>
    <capstan:actuator name="m3" max_tension="40"/>
  </capstan:tendon>
  <capstan:tendon name="t4" type="open">
    <capstan:wrap pulley="p7" sense="-"/>
    <capstan:via link="link1" xyz="0.03 0 0"/>
    <capstan:via link="link1" xyz="-0.03 0 0.1"/>
    <capstan:wrap pulley="p8" sense="+"/>
    <capstan:wrap pulley="p3" sense="-"/>
    <capstan:actuator name="m4" max_tension="40"/>
  </capstan:tendon>
</robot>
