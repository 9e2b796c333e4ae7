<!-- written by capstan convert (MJCF) -->
<mujoco model="multi_robot_example">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <asset>
    <material name="black" rgba="0 0 0 1"/>
    <material name="blue" rgba="0 0 0.8 1"/>
    <material name="green" rgba="0 0.8 0 1"/>
    <material name="grey" rgba="0.2 0.2 0.2 1"/>
    <material name="orange" rgba="1 0.4235294117647059 0.0392156862745098 1"/>
    <material name="brown" rgba="0.8705882352941177 0.8117647058823529 0.7647058823529411 1"/>
    <material name="red" rgba="0.8 0 0 1"/>
    <material name="yellow" rgba="1 1 0 1"/>
    <material name="white" rgba="1 1 1 1"/>
  </asset>
  <worldbody>
    <body name="rrbot_base_link" pos="1 0 0">
      <inertial pos="0 0 1" mass="1" diaginertia="0.3341666666666666 0.3341666666666666 0.001666666666666667"/>
      <geom type="box" size="0.05 0.05 1" pos="0 0 1"/>
      <geom type="box" size="0.05 0.05 1" pos="0 0 1" contype="0" conaffinity="0" group="1" density="0" material="orange"/>
      <body name="rrbot_link1" pos="0 0.1 1.95">
        <inertial pos="0 0 0.45" mass="1" diaginertia="0.08416666666666667 0.08416666666666667 0.001666666666666667"/>
        <joint name="rrbot_joint1" type="hinge" axis="0 1 0" actuatorfrcrange="-100 100" damping="0.7"/>
        <geom type="box" size="0.05 0.05 0.5" pos="0 0 0.45"/>
        <geom type="box" size="0.05 0.05 0.5" pos="0 0 0.45" contype="0" conaffinity="0" group="1" density="0" material="yellow"/>
        <body name="rrbot_link2" pos="0 0.1 0.9">
          <inertial pos="0 0 0.45" mass="1" diaginertia="0.08416666666666667 0.08416666666666667 0.001666666666666667"/>
          <joint name="rrbot_joint2" type="hinge" axis="0 1 0" actuatorfrcrange="-100 100" damping="0.7"/>
          <geom type="box" size="0.05 0.05 0.5" pos="0 0 0.45"/>
          <geom type="box" size="0.05 0.05 0.5" pos="0 0 0.45" contype="0" conaffinity="0" group="1" density="0" material="orange"/>
          <body name="rrbot_tool_link" pos="0 0 1"/>
        </body>
      </body>
    </body>
    <body name="rrbot_with_sensor_base_link" pos="-1 0 0">
      <inertial pos="0 0 1" mass="1" diaginertia="0.3341666666666666 0.3341666666666666 0.001666666666666667"/>
      <geom type="box" size="0.05 0.05 1" pos="0 0 1"/>
      <geom type="box" size="0.05 0.05 1" pos="0 0 1" contype="0" conaffinity="0" group="1" density="0" material="orange"/>
      <body name="rrbot_with_sensor_link1" pos="0 0.1 1.95">
        <inertial pos="0 0 0.45" mass="1" diaginertia="0.08416666666666667 0.08416666666666667 0.001666666666666667"/>
        <joint name="rrbot_with_sensor_joint1" type="hinge" axis="0 1 0" actuatorfrcrange="-100 100" damping="0.7"/>
        <geom type="box" size="0.05 0.05 0.5" pos="0 0 0.45"/>
        <geom type="box" size="0.05 0.05 0.5" pos="0 0 0.45" contype="0" conaffinity="0" group="1" density="0" material="yellow"/>
        <body name="rrbot_with_sensor_link2" pos="0 0.1 0.9">
          <inertial pos="0 0 0.45" mass="1" diaginertia="0.08416666666666667 0.08416666666666667 0.001666666666666667"/>
          <joint name="rrbot_with_sensor_joint2" type="hinge" axis="0 1 0" actuatorfrcrange="-100 100" damping="0.7"/>
          <geom type="box" size="0.05 0.05 0.5" pos="0 0 0.45"/>
          <geom type="box" size="0.05 0.05 0.5" pos="0 0 0.45" contype="0" conaffinity="0" group="1" density="0" material="orange"/>
          <body name="rrbot_with_sensor_tool_link" pos="0 0 1"/>
        </body>
      </body>
    </body>
    <body name="threedofbot_base_link" pos="0 1 0">
      <inertial pos="0 0 1" mass="1" diaginertia="0.3341666666666666 0.3341666666666666 0.001666666666666667"/>
      <geom type="box" size="0.05 0.05 1" pos="0 0 1"/>
      <geom type="box" size="0.05 0.05 1" pos="0 0 1" contype="0" conaffinity="0" group="1" density="0" material="orange"/>
      <body name="threedofbot_link1" pos="0 0.1 1.95">
        <inertial pos="0 0 0.2" mass="1" diaginertia="0.021666666666666667 0.021666666666666667 0.001666666666666667"/>
        <joint name="threedofbot_joint1" type="hinge" axis="0 1 0" damping="0.7"/>
        <geom type="box" size="0.05 0.05 0.25" pos="0 0 0.2"/>
        <geom type="box" size="0.05 0.05 0.25" pos="0 0 0.2" contype="0" conaffinity="0" group="1" density="0" material="yellow"/>
        <body name="threedofbot_link2" pos="0 0.1 0.4">
          <inertial pos="0 0 0.2" mass="1" diaginertia="0.021666666666666667 0.021666666666666667 0.001666666666666667"/>
          <joint name="threedofbot_joint2" type="hinge" axis="0 1 0" damping="0.7"/>
          <geom type="box" size="0.05 0.05 0.25" pos="0 0 0.2"/>
          <geom type="box" size="0.05 0.05 0.25" pos="0 0 0.2" contype="0" conaffinity="0" group="1" density="0" material="orange"/>
          <body name="threedofbot_link3" pos="0 0.1 0.4">
            <inertial pos="0 0 0.45" mass="1" diaginertia="0.08416666666666667 0.08416666666666667 0.001666666666666667"/>
            <joint name="threedofbot_joint3" type="hinge" axis="0 1 0" damping="0.7"/>
            <geom type="box" size="0.05 0.05 0.5" pos="0 0 0.45"/>
            <geom type="box" size="0.05 0.05 0.5" pos="0 0 0.45" contype="0" conaffinity="0" group="1" density="0" material="yellow"/>
            <body name="threedofbot_tool_link" pos="0 0 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
