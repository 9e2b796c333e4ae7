<!-- written by capstan convert (MJCF) -->
<mujoco model="gripper_finger">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <worldbody>
    <body name="base">
      <inertial pos="-0.03 0 0" mass="0.4" diaginertia="0.000136667 0.000173333 0.000203333"/>
      <geom type="box" size="0.03 0.025 0.02" pos="-0.03 0 0"/>
      <geom type="box" size="0.03 0.025 0.02" pos="-0.03 0 0" contype="0" conaffinity="0" group="1" density="0"/>
      <body name="phalanx1">
        <inertial pos="0.0275 0 0" mass="0.021" diaginertia="8.505e-7 5.719e-6 5.719e-6"/>
        <joint name="j1" type="hinge" axis="0 1 0" range="-0.1 1.5" actuatorfrcrange="-3 3" stiffness="0.08"/>
        <geom type="cylinder" size="0.009 0.0275" pos="0.0275 0 0" quat="0.7071067811865476 0 0.7071067811865475 0"/>
        <geom type="cylinder" size="0.009 0.0275" pos="0.0275 0 0" quat="0.7071067811865476 0 0.7071067811865475 0" contype="0" conaffinity="0" group="1" density="0"/>
        <body name="phalanx2" pos="0.055 0 0">
          <inertial pos="0.02 0 0" mass="0.0153" diaginertia="6.1965e-7 2.34982e-6 2.34982e-6"/>
          <joint name="j2" type="hinge" axis="0 1 0" range="-0.1 1.5" actuatorfrcrange="-2 2" stiffness="0.05"/>
          <geom type="cylinder" size="0.009 0.02" pos="0.02 0 0" quat="0.7071067811865476 0 0.7071067811865475 0"/>
          <geom type="cylinder" size="0.009 0.02" pos="0.02 0 0" quat="0.7071067811865476 0 0.7071067811865475 0" contype="0" conaffinity="0" group="1" density="0"/>
          <body name="fingertip" pos="0.04 0 0">
            <inertial pos="0.015 0 0" mass="0.0115" diaginertia="4.6575e-7 1.09537e-6 1.09537e-6"/>
            <joint name="j3" type="hinge" axis="0 1 0" range="-0.1 1.5" actuatorfrcrange="-1 1" stiffness="0.03" springref="0.2"/>
            <geom type="cylinder" size="0.009 0.015" pos="0.015 0 0" quat="0.7071067811865476 0 0.7071067811865475 0"/>
            <geom type="cylinder" size="0.009 0.015" pos="0.015 0 0" quat="0.7071067811865476 0 0.7071067811865475 0" contype="0" conaffinity="0" group="1" density="0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="flexor">
      <joint joint="j1" coef="0.01"/>
      <joint joint="j2" coef="0.008"/>
      <joint joint="j3" coef="0.006"/>
    </fixed>
  </tendon>
  <actuator>
    <motor name="gripper_motor" tendon="flexor" gear="100" ctrlrange="0 0.08" forcerange="0 0.08"/>
  </actuator>
</mujoco>
