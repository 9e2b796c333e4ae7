<?xml version="1.0"?>
<!-- A three-joint gripper finger driven by one tendon (capstan extension 1.1,
     docs/examples/gripper-finger.md): an open flexor, pulled by a force-controlled motor in the
     gripper's base, runs over free idlers on the base joint j1 and the middle joint j2 and ends on
     a pulley fixed to the fingertip at j3. Three return springs open the finger; the fingertip's
     spring is preloaded toward a slight curl (rest 0.2 rad). One input, three joints: the springs
     set two motions, which is what lets the finger wrap around an object. -->
<robot name="gripper_finger" xmlns:capstan="urn:capstan:tendon:1">
  <link name="base">
    <inertial>
      <origin xyz="-0.03 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000136667" ixy="0" ixz="0" iyy="0.000173333" iyz="0" izz="0.000203333"/>
    </inertial>
    <visual>
      <origin xyz="-0.03 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.05 0.04"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.03 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.05 0.04"/></geometry>
    </collision>
  </link>
  <link name="phalanx1">
    <inertial>
      <origin xyz="0.0275 0 0" rpy="0 0 0"/>
      <mass value="0.021"/>
      <inertia ixx="8.505e-07" ixy="0" ixz="0" iyy="5.719e-06" iyz="0" izz="5.719e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.0275 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.009" length="0.055"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0275 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.009" length="0.055"/></geometry>
    </collision>
  </link>
  <link name="phalanx2">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.0153"/>
      <inertia ixx="6.1965e-07" ixy="0" ixz="0" iyy="2.34982e-06" iyz="0" izz="2.34982e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.009" length="0.04"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.02 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.009" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="fingertip">
    <inertial>
      <origin xyz="0.015 0 0" rpy="0 0 0"/>
      <mass value="0.0115"/>
      <inertia ixx="4.6575e-07" ixy="0" ixz="0" iyy="1.09537e-06" iyz="0" izz="1.09537e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.015 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.009" length="0.03"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.015 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.009" length="0.03"/></geometry>
    </collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="phalanx1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="1.5" effort="3" velocity="6"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="phalanx1"/>
    <child link="phalanx2"/>
    <origin xyz="0.055 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="1.5" effort="2" velocity="6"/>
  </joint>
  <joint name="j3" type="revolute">
    <parent link="phalanx2"/>
    <child link="fingertip"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="1.5" effort="1" velocity="6"/>
  </joint>
  <capstan:pulley name="idler1" joint="j1" radius="0.010"/>
  <capstan:pulley name="idler2" joint="j2" radius="0.008"/>
  <capstan:pulley name="tip_pulley" joint="j3" radius="0.006" fixed_to="fingertip"/>
  <capstan:tendon name="flexor" type="open">
    <capstan:wrap pulley="idler1" sense="+"/>
    <capstan:wrap pulley="idler2" sense="+"/>
    <capstan:wrap pulley="tip_pulley" sense="+"/>
    <capstan:actuator name="gripper_motor" control="force" reduction="1" max_tension="8"/>
  </capstan:tendon>
  <capstan:spring joint="j1" stiffness="0.08"/>
  <capstan:spring joint="j2" stiffness="0.05"/>
  <capstan:spring joint="j3" stiffness="0.03" rest="0.2"/>
</robot>
