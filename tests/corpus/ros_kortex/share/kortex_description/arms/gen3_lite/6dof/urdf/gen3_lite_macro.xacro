<?xml version="1.0"?>

<robot name="gen3_lite_arm" xmlns:xacro="http://ros.org/wiki/xacro">

  <!-- Propagate last link name information because it is the gripper's parent link -->
  <xacro:property name="last_arm_link" value="dummy_link"/>

  <xacro:macro name="load_arm" params="parent:='' dof vision prefix *origin">
    <link name="${prefix}base_link">
      <inertial>
        <origin xyz="0.00244324 0.00015573 0.08616742" rpy="0 0 0" />
        <mass value="1.14608471" />
        <inertia ixx="0.00335854" ixy="3.9E-07" ixz="0.00010989" iyy="0.003311" iyz="1.91E-06" izz="0.00077158" />
      </inertial>
      <visual>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry>
          <mesh filename="package://kortex_description/arms/gen3_lite/${dof}dof/meshes/base_link.STL" />
        </geometry>
        <material name="">
          <color rgba="0.803 0.824 0.820 1" />
        </material>
      </visual>
      <collision>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry>
          <mesh filename="package://kortex_description/arms/gen3_lite/${dof}dof/meshes/base_link.STL" />
        </geometry>
      </collision>
    </link>
    <gazebo reference="${prefix}base_link">
      <material>Kortex/Gray</material>
    </gazebo>
    <link name="${prefix}shoulder_link">
      <inertial>
        <origin xyz="2.477E-05 0.02213531 0.09937686" rpy="0 0 0" />
        <mass value="0.95974404" />
        <inertia ixx="0.00165947" ixy="2E-08" ixz="3.6E-07" iyy="0.00140355" iyz="0.00034927" izz="0.00089493" />
      </inertial>
      <visual>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry>
          <mesh filename="package://kortex_description/arms/gen3_lite/${dof}dof/meshes/shoulder_link.STL" />
        </geometry>
        <material name="">
          <color rgba="0.803 0.824 0.820 1" />
        </material>
      </visual>
      <collision>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry>
          <mesh filename="package://kortex_description/arms/gen3_lite/${dof}dof/meshes/shoulder_link.STL" />
        </geometry>
      </collision>
    </link>
    <gazebo reference="${prefix}shoulder_link">
      <material>Kortex/Gray</material>
    </gazebo>
    <joint name="${prefix}joint_1" type="revolute">
      <origin xyz="0 0 0.12825" rpy="0 0 0" />
      <parent link="${prefix}base_link" />
      <child link="${prefix}shoulder_link" />
      <axis xyz="0 0 1" />
      <limit lower="-2.68" upper="2.68" effort="10" velocity="1.6" />
    </joint>
    <link name="${prefix}arm_link">
      <inertial>
        <origin xyz="0.02998299 0.21154808 0.0453031" rpy="0 0 0" />
        <mass value="1.17756164" />
        <inertia ixx="0.01149277" ixy="1E-06" ixz="1.6E-07" iyy="0.00102851" iyz="0.00140765" izz="0.01133492" />
      </inertial>
      <visual>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry>
          <mesh filename="package://kortex_description/arms/gen3_lite/${dof}dof/meshes/arm_link.STL" />
        </geometry>
        <material name="">
          <color rgba="0.803 0.824 0.820 1" />
        </material>
      </visual>
      <collision>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry>
          <mesh filename="package://kortex_description/arms/gen3_lite/${dof}dof/meshes/arm_link.STL" />
        </geometry>
      </collision>
    </link>
    <gazebo reference="${prefix}arm_link">
      <material>Kortex/Gray</material>
    </gazebo>
    <joint name="${prefix}joint_2" type="revolute">
      <origin xyz="0 -0.03 0.115" rpy="1.5708 0 0" />
      <parent link="${prefix}shoulder_link" />
      <child link="${prefix}arm_link" />
      <axis xyz="0 0 1" />
      <limit lower="-2.61" upper="2.61" effort="14" velocity="1.6" />
    </joint>
    <link name="${prefix}forearm_link">
      <inertial>
        <origin xyz="0.0301559 0.09502206 0.0073555" rpy="0 0 0" />
        <mass value="0.59767669" />
        <inertia ixx="0.00163256" ixy="7.11E-06" ixz="1.54E-06" iyy="0.00029798" iyz="9.587E-05" izz="0.00169091" />
      </inertial>
      <visual>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry>
          <mesh filename="package://kortex_description/arms/gen3_lite/${dof}dof/meshes/forearm_link.STL" />
        </geometry>
        <material name="">
          <color rgba="0.803 0.824 0.820 1" />
        </material>
      </visual>
      <collision>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry>
          <mesh filename="package://kortex_description/arms/gen3_lite/${dof}dof/meshes/forearm_link.STL" />
        </geometry>
      </collision>
    </link>
    <gazebo reference="${prefix}forearm_link">
      <material>Kortex/Gray</material>
    </gazebo>
    <joint name="${prefix}joint_3" type="revolute">
      <origin xyz="0 0.28 0" rpy="-3.1416 0 0" />
      <parent link="${prefix}arm_link" />
      <child link="${prefix}forearm_link" />
      <axis xyz="0 0 1" />
      <limit lower="-2.61" upper="2.61" effort="10" velocity="1.6" />
    </joint>
    <link name="${prefix}lower_wrist_link">
      <inertial>
        <origin xyz="0.00575149 0.01000443 0.08719207" rpy="0 0 0" />
        <mass value="0.52693412" />
        <inertia ixx="0.00069098" ixy="2.4E-07" ixz="0.00016483" iyy="0.00078519" iyz="7.4E-07" izz="0.00034115" />
      </inertial>
      <visual>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry>
          <mesh filename="package://kortex_description/arms/gen3_lite/${dof}dof/meshes/lower_wrist_link.STL" />
        </geometry>
        <material name="">
          <color rgba="0.803 0.824 0.820 1" />
        </material>
      </visual>
      <collision>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry>
          <mesh filename="package://kortex_description/arms/gen3_lite/${dof}dof/meshes/lower_wrist_link.STL" />
        </geometry>
      </collision>
    </link>
    <gazebo reference="${prefix}lower_wrist_link">
      <material>Kortex/Gray</material>
    </gazebo>
    <joint name="${prefix}joint_4" type="revolute">
      <origin xyz="0 -0.14 0.02" rpy="1.5708 0 0" />
      <parent link="${prefix}forearm_link" />
      <child link="${prefix}lower_wrist_link" />
      <axis xyz="0 0 1" />
      <limit lower="-2.6" upper="2.6" effort="7" velocity="1.6" />
    </joint>
    <link name="${prefix}upper_wrist_link">
      <inertial>
        <origin xyz="0.08056517 0.00980409 0.01872799" rpy="0 0 0" />
        <mass value="0.58097325" />
        <inertia ixx="0.00021268" ixy="5.21E-06" ixz="2.91E-06" iyy="0.00106371" iyz="1.1E-07" izz="0.00108465" />
      </inertial>
      <visual>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry>
          <mesh filename="package://kortex_description/arms/gen3_lite/${dof}dof/meshes/upper_wrist_link.STL" />
        </geometry>
        <material name="">
          <color rgba="0.803 0.824 0.820 1" />
        </material>
      </visual>
      <collision>
        <origin xyz="0 0 0" rpy="0 0 0" />
        <geometry>
          <mesh filename="package://kortex_description/arms/gen3_lite/${dof}dof/meshes/upper_wrist_link.STL" />
        </geometry>
      </collision>
    </link>
    <gazebo reference="${prefix}upper_wrist_link">
      <material>Kortex/Gray</material>
    </gazebo>
    <joint name="${prefix}joint_5" type="revolute">
      <origin xyz="0.0285 0 0.105" rpy="0 1.5708 0" />
      <parent link="${prefix}lower_wrist_link" />
      <child link="${prefix}upper_wrist_link" />
      <axis xyz="0 0 1" />
      <limit lower="-2.53" upper="2.53" effort="7" velocity="1.6" />
    </joint>
    <link name="${prefix}end_effector_link"/>
    <joint name="${prefix}joint_6" type="revolute">
      <origin xyz="-0.105 0 0.0285" rpy="0 -1.5708 0" />
      <parent link="${prefix}upper_wrist_link" />
      <child link="${prefix}end_effector_link" />
      <axis xyz="0 0 1" />
      <limit lower="-2.6" upper="2.6" effort="7" velocity="3.2" />
    </joint>
    <link name="${prefix}dummy_link" />
    <joint name="${prefix}end_effector" type="fixed">
      <origin xyz="0 0 0" rpy="0 0 0" />
      <parent link="${prefix}end_effector_link" />
      <child link="${prefix}dummy_link" />
      <axis xyz="0 0 1" />
      <limit lower="0" upper="0" effort="0" velocity="0" />
    </joint>
  </xacro:macro>
</robot>
