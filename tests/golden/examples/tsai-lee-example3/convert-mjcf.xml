<!-- written by capstan convert (MJCF) -->
<mujoco model="six_dof">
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
          <inertial pos="0.125 0 0" mass="0.2" diaginertia="0.0000225 0.00105292 0.00105292"/>
          <joint name="j2" type="hinge" axis="0 1 0" range="-1.5 1.5" actuatorfrcrange="-5 5"/>
          <geom type="cylinder" size="0.015 0.125" pos="0.125 0 0" quat="0.7071067811865476 0 0.7071067811865475 0"/>
          <geom type="cylinder" size="0.015 0.125" pos="0.125 0 0" quat="0.7071067811865476 0 0.7071067811865475 0" contype="0" conaffinity="0" group="1" density="0"/>
          <body name="link3" pos="0.25 0 0">
            <inertial pos="0.1 0 0" mass="0.2" diaginertia="0.0000225 0.000677917 0.000677917"/>
            <joint name="j3" type="hinge" axis="0 1 0" range="-1.5 1.5" actuatorfrcrange="-5 5"/>
            <geom type="cylinder" size="0.015 0.1" pos="0.1 0 0" quat="0.7071067811865476 0 0.7071067811865475 0"/>
            <geom type="cylinder" size="0.015 0.1" pos="0.1 0 0" quat="0.7071067811865476 0 0.7071067811865475 0" contype="0" conaffinity="0" group="1" density="0"/>
            <body name="link4" pos="0.2 0 0">
              <inertial pos="0.025 0 0" mass="0.2" diaginertia="0.0000225 0.0000529167 0.0000529167"/>
              <joint name="j4" type="hinge" axis="1 0 0" range="-1.5 1.5" actuatorfrcrange="-5 5"/>
              <geom type="cylinder" size="0.015 0.025" pos="0.025 0 0" quat="0.7071067811865476 0 0.7071067811865475 0"/>
              <geom type="cylinder" size="0.015 0.025" pos="0.025 0 0" quat="0.7071067811865476 0 0.7071067811865475 0" contype="0" conaffinity="0" group="1" density="0"/>
              <body name="link5" pos="0.05 0 0">
                <inertial pos="0.025 0 0" mass="0.2" diaginertia="0.0000225 0.0000529167 0.0000529167"/>
                <joint name="j5" type="hinge" axis="0 1 0" range="-1.5 1.5" actuatorfrcrange="-5 5"/>
                <geom type="cylinder" size="0.015 0.025" pos="0.025 0 0" quat="0.7071067811865476 0 0.7071067811865475 0"/>
                <geom type="cylinder" size="0.015 0.025" pos="0.025 0 0" quat="0.7071067811865476 0 0.7071067811865475 0" contype="0" conaffinity="0" group="1" density="0"/>
                <body name="link6" pos="0.05 0 0">
                  <inertial pos="0.015 0 0" mass="0.2" diaginertia="0.0000225 0.00002625 0.00002625"/>
                  <joint name="j6" type="hinge" axis="1 0 0" range="-1.5 1.5" actuatorfrcrange="-5 5"/>
                  <geom type="cylinder" size="0.015 0.015" pos="0.015 0 0" quat="0.7071067811865476 0 0.7071067811865475 0"/>
                  <geom type="cylinder" size="0.015 0.015" pos="0.015 0 0" quat="0.7071067811865476 0 0.7071067811865475 0" contype="0" conaffinity="0" group="1" density="0"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="t7">
      <joint joint="j1" coef="0.0131"/>
      <joint joint="j2" coef="0.0113"/>
    </fixed>
    <fixed name="t8">
      <joint joint="j1" coef="0.0131"/>
      <joint joint="j2" coef="0.0113"/>
      <joint joint="j3" coef="0.0097"/>
    </fixed>
    <fixed name="t9">
      <joint joint="j1" coef="0.0131"/>
      <joint joint="j2" coef="0.0113"/>
      <joint joint="j3" coef="0.0097"/>
      <joint joint="j4" coef="0.0083"/>
    </fixed>
    <fixed name="t10">
      <joint joint="j1" coef="0.0131"/>
      <joint joint="j2" coef="0.0113"/>
      <joint joint="j3" coef="0.0097"/>
      <joint joint="j4" coef="-0.0083"/>
      <joint joint="j5" coef="-0.0071"/>
    </fixed>
    <fixed name="t11">
      <joint joint="j1" coef="0.0131"/>
      <joint joint="j2" coef="0.0113"/>
      <joint joint="j3" coef="-0.0097"/>
      <joint joint="j4" coef="-0.0083"/>
      <joint joint="j5" coef="-0.0071"/>
      <joint joint="j6" coef="0.0059"/>
    </fixed>
  </tendon>
  <actuator>
    <motor name="m1" joint="j1"/>
    <motor name="m7" tendon="t7" gear="76.33587786259541"/>
    <motor name="m8" tendon="t8" gear="76.33587786259541"/>
    <motor name="m9" tendon="t9" gear="76.33587786259541"/>
    <motor name="m10" tendon="t10" gear="76.33587786259541"/>
    <motor name="m11" tendon="t11" gear="76.33587786259541"/>
  </actuator>
</mujoco>
