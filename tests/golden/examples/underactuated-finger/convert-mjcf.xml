<!-- written by capstan convert (MJCF) -->
<mujoco model="underactuated_finger">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <worldbody>
    <body name="palm">
      <inertial pos="-0.045 0 0" mass="0.25" diaginertia="0.000146354 0.000181771 0.000302083"/>
      <geom type="box" size="0.045 0.04 0.0125" pos="-0.045 0 0"/>
      <geom type="box" size="0.045 0.04 0.0125" pos="-0.045 0 0" contype="0" conaffinity="0" group="1" density="0"/>
      <body name="proximal">
        <inertial pos="0.025 0 0" mass="0.0151" diaginertia="4.832e-7 3.38743e-6 3.38743e-6"/>
        <joint name="j1" type="hinge" axis="0 1 0" range="-0.2 1.6" actuatorfrcrange="-2 2" stiffness="0.06"/>
        <geom type="cylinder" size="0.008 0.025" pos="0.025 0 0" quat="0.7071067811865476 0 0.7071067811865475 0"/>
        <geom type="cylinder" size="0.008 0.025" pos="0.025 0 0" quat="0.7071067811865476 0 0.7071067811865475 0" contype="0" conaffinity="0" group="1" density="0"/>
        <body name="distal" pos="0.05 0 0">
          <inertial pos="0.0175 0 0" mass="0.0106" diaginertia="3.392e-7 1.25168e-6 1.25168e-6"/>
          <joint name="j2" type="hinge" axis="0 1 0" range="-0.2 1.6" actuatorfrcrange="-1 1" stiffness="0.03"/>
          <geom type="cylinder" size="0.008 0.0175" pos="0.0175 0 0" quat="0.7071067811865476 0 0.7071067811865475 0"/>
          <geom type="cylinder" size="0.008 0.0175" pos="0.0175 0 0" quat="0.7071067811865476 0 0.7071067811865475 0" contype="0" conaffinity="0" group="1" density="0"/>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="flexor">
      <joint joint="j1" coef="0.009"/>
      <joint joint="j2" coef="0.006"/>
    </fixed>
  </tendon>
  <actuator>
    <motor name="flexor_motor" tendon="flexor" gear="111.11111111111111" ctrlrange="0 0.063" forcerange="0 0.063"/>
  </actuator>
</mujoco>
