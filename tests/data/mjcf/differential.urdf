<?xml version="1.0"?>
<!-- capstan test robot: a ros2_control DifferentialTransmission over two joints, and its ROS 1 twin over the next two. -->
<robot name="differential">
  <link name="base"/>
  <link name="a"><inertial><origin xyz="0.05 0 0"/><mass value="0.3"/>
    <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>
    <visual><origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.01" length="0.1"/></geometry></visual></link>
  <link name="b"><inertial><origin xyz="0.05 0 0"/><mass value="0.3"/>
    <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>
    <visual><origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.01" length="0.1"/></geometry></visual></link>
  <link name="c"><inertial><origin xyz="0.05 0 0"/><mass value="0.3"/>
    <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>
    <visual><origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.01" length="0.1"/></geometry></visual></link>
  <link name="d"><inertial><origin xyz="0.05 0 0"/><mass value="0.3"/>
    <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>
    <visual><origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.01" length="0.1"/></geometry></visual></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/>
    <origin xyz="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1000" velocity="5"/></joint>
  <joint name="j2" type="revolute"><parent link="a"/><child link="b"/>
    <origin xyz="0.1 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1000" velocity="5"/></joint>
  <joint name="j3" type="revolute"><parent link="b"/><child link="c"/>
    <origin xyz="0.1 0 0"/><axis xyz="1 0 0"/><limit lower="-2" upper="2" effort="1000" velocity="5"/></joint>
  <joint name="j4" type="revolute"><parent link="c"/><child link="d"/>
    <origin xyz="0.1 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1000" velocity="5"/></joint>
  <ros2_control name="hw" type="system">
    <hardware><plugin>mock_components/GenericSystem</plugin></hardware>
    <joint name="j1"><command_interface name="effort"/></joint>
    <joint name="j2"><command_interface name="effort"/></joint>
    <transmission name="t12">
      <plugin>transmission_interface/DifferentialTransmission</plugin>
      <actuator name="a1" role="actuator1"><mechanical_reduction>10</mechanical_reduction></actuator>
      <actuator name="a2" role="actuator2"><mechanical_reduction>-3</mechanical_reduction></actuator>
      <joint name="j1" role="joint1"><mechanical_reduction>2</mechanical_reduction></joint>
      <joint name="j2" role="joint2"><mechanical_reduction>0.5</mechanical_reduction></joint>
    </transmission>
  </ros2_control>
  <transmission name="t34">
    <type>transmission_interface/DifferentialTransmission</type>
    <actuator name="a3"><role>actuator1</role><mechanicalReduction>4</mechanicalReduction></actuator>
    <actuator name="a4"><role>actuator2</role><mechanicalReduction>7</mechanicalReduction></actuator>
    <joint name="j3"><role>joint1</role><mechanicalReduction>1.5</mechanicalReduction><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <joint name="j4"><role>joint2</role><mechanicalReduction>-2</mechanicalReduction><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
  </transmission>
</robot>
