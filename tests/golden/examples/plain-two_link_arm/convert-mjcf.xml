<!-- written by capstan convert (MJCF) -->
<mujoco model="two_link_arm">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <asset>
    <material name="grey" rgba="0.6 0.6 0.6 1"/>
    <material name="orange" rgba="1 0.5 0 1"/>
  </asset>
  <worldbody>
    <body name="base_link">
      <inertial pos="0 0 0" mass="2" diaginertia="0.01 0.01 0.01"/>
      <geom type="cylinder" size="0.05 0.05"/>
      <geom type="cylinder" size="0.05 0.05" contype="0" conaffinity="0" group="1" density="0" material="grey"/>
      <body name="upper_arm" pos="0 0 0.05">
        <inertial pos="0 0 0.15" mass="1" diaginertia="0.0077 0.0077 0.0005"/>
        <joint name="shoulder" type="hinge" axis="0 1 0" range="-1.57 1.57" actuatorfrcrange="-20 20" damping="0.1" frictionloss="0.01"/>
        <geom type="box" size="0.02 0.02 0.15" pos="0 0 0.15"/>
        <geom type="box" size="0.02 0.02 0.15" pos="0 0 0.15" contype="0" conaffinity="0" group="1" density="0" material="orange"/>
        <body name="forearm" pos="0 0 0.3">
          <inertial pos="0 0 0.125" mass="0.5" diaginertia="0.0027 0.0027 0.0002"/>
          <joint name="elbow" type="hinge" axis="0 1 0" range="-2.5 2.5" actuatorfrcrange="-10 10"/>
          <geom type="cylinder" size="0.02 0.125" pos="0 0 0.125"/>
          <geom type="cylinder" size="0.02 0.125" pos="0 0 0.125" contype="0" conaffinity="0" group="1" density="0" material="grey"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="shoulder_motor" joint="shoulder" gear="50"/>
  </actuator>
</mujoco>
