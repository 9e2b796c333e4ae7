<!-- written by capstan convert (MJCF) -->
<mujoco model="diffdrive_robot">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <asset>
    <material name="black" rgba="0 0 0 1"/>
    <material name="blue" rgba="0 0 0.8 1"/>
    <material name="green" rgba="0 0.8 0 1"/>
    <material name="grey" rgba="0.2 0.2 0.2 1"/>
    <material name="orange" rgba="1 0.4235294117647059 0.0392156862745098 1"/>
    <material name="brown" rgba="0.8705882352941177 0.8117647058823529 0.7647058823529411 1"/>
    <material name="red" rgba="0.8 0 0 1"/>
    <material name="white" rgba="1 1 1 1"/>
  </asset>
  <worldbody>
    <body name="base_link">
      <inertial pos="0 0 0" mass="0.3" diaginertia="0.00031250000000000006 0.00031250000000000006 0.0005"/>
      <geom type="box" size="0.05 0.05 0.025"/>
      <geom type="box" size="0.05 0.05 0.025" pos="0 0 0.025" contype="0" conaffinity="0" group="1" density="0" material="orange"/>
      <body name="left_wheel" pos="0 -0.05 -0.025">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000026875 0.000033749999999999994 0.000026875"/>
        <joint name="left_wheel_joint" type="hinge" axis="0 1 0" actuatorfrcrange="-100 100" damping="0.2"/>
        <geom type="cylinder" size="0.015 0.01" quat="0.7071067811865476 0.7071067811865475 0 0"/>
        <geom type="cylinder" size="0.015 0.01" quat="0.7071067811865476 0.7071067811865475 0 0" contype="0" conaffinity="0" group="1" density="0" material="black"/>
      </body>
      <body name="right_wheel" pos="0 0.05 -0.025">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000026875 0.000033749999999999994 0.000026875"/>
        <joint name="right_wheel_joint" type="hinge" axis="0 1 0" actuatorfrcrange="-100 100" damping="0.2"/>
        <geom type="cylinder" size="0.015 0.01" quat="0.7071067811865476 0.7071067811865475 0 0"/>
        <geom type="cylinder" size="0.015 0.01" quat="0.7071067811865476 0.7071067811865475 0 0" contype="0" conaffinity="0" group="1" density="0" material="black"/>
      </body>
      <body name="caster_frontal_wheel" pos="0.035 0 -0.025">
        <inertial pos="0 0 0" mass="0.1" diaginertia="9.000000000000002e-6 9.000000000000002e-6 9.000000000000002e-6"/>
        <geom type="sphere" size="0.015"/>
        <geom type="sphere" size="0.015" contype="0" conaffinity="0" group="1" density="0" material="white"/>
      </body>
      <body name="caster_rear_wheel" pos="-0.035 0 -0.025">
        <inertial pos="0 0 0" mass="0.1" diaginertia="9.000000000000002e-6 9.000000000000002e-6 9.000000000000002e-6"/>
        <geom type="sphere" size="0.015"/>
        <geom type="sphere" size="0.015" contype="0" conaffinity="0" group="1" density="0" material="white"/>
      </body>
    </body>
  </worldbody>
</mujoco>
