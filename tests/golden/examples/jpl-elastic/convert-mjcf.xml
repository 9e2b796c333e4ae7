<!-- written by capstan convert (MJCF) -->
<mujoco model="stanford_jpl_finger">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <worldbody>
    <body name="base">
      <inertial pos="0 0 0.025" mass="0.5" diaginertia="0.000132292 0.000132292 0.00005625"/>
      <geom type="cylinder" size="0.015 0.025" pos="0 0 0.025"/>
      <geom type="cylinder" size="0.015 0.025" pos="0 0 0.025" contype="0" conaffinity="0" group="1" density="0"/>
      <body name="link1" pos="0 0 0.05">
        <inertial pos="0 0 0.05" mass="0.2" diaginertia="0.000177917 0.000177917 0.0000225"/>
        <joint name="j1" type="hinge" axis="0 0 1" range="-1.5 1.5" actuatorfrcrange="-5 5"/>
        <geom type="cylinder" size="0.015 0.05" pos="0 0 0.05"/>
        <geom type="cylinder" size="0.015 0.05" pos="0 0 0.05" contype="0" conaffinity="0" group="1" density="0"/>
        <body name="link2" pos="0 0 0.1">
          <inertial pos="0.1 0 0" mass="0.2" diaginertia="0.0000225 0.000677917 0.000677917"/>
          <joint name="j2" type="hinge" axis="0 1 0" range="-1.5 1.5" actuatorfrcrange="-5 5"/>
          <geom type="cylinder" size="0.015 0.1" pos="0.1 0 0" quat="0.7071067811865476 0 0.7071067811865475 0"/>
          <geom type="cylinder" size="0.015 0.1" pos="0.1 0 0" quat="0.7071067811865476 0 0.7071067811865475 0" contype="0" conaffinity="0" group="1" density="0"/>
          <body name="link3" pos="0.2 0 0">
            <inertial pos="0.075 0 0" mass="0.2" diaginertia="0.0000225 0.00038625 0.00038625"/>
            <joint name="j3" type="hinge" axis="0 1 0" range="-1.5 1.5" actuatorfrcrange="-5 5"/>
            <geom type="cylinder" size="0.015 0.075" pos="0.075 0 0" quat="0.7071067811865476 0 0.7071067811865475 0"/>
            <geom type="cylinder" size="0.015 0.075" pos="0.075 0 0" quat="0.7071067811865476 0 0.7071067811865475 0" contype="0" conaffinity="0" group="1" density="0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="t1">
      <joint joint="j1" coef="0.01"/>
      <joint joint="j2" coef="0.008"/>
    </fixed>
    <fixed name="t2">
      <joint joint="j1" coef="0.01"/>
      <joint joint="j2" coef="-0.008"/>
    </fixed>
    <fixed name="t3">
      <joint joint="j1" coef="-0.01"/>
      <joint joint="j2" coef="0.008"/>
      <joint joint="j3" coef="0.006"/>
    </fixed>
    <fixed name="t4">
      <joint joint="j1" coef="-0.01"/>
      <joint joint="j2" coef="-0.008"/>
      <joint joint="j3" coef="-0.006"/>
    </fixed>
  </tendon>
  <actuator>
    <position name="m1" tendon="t1" kp="2000" forcerange="0 40"/>
    <position name="m2" tendon="t2" kp="2000" forcerange="0 40"/>
    <position name="m3" tendon="t3" kp="1000" forcerange="0 40"/>
    <position name="m4" tendon="t4" kp="1000" forcerange="0 40"/>
  </actuator>
</mujoco>
