<!-- written by capstan convert (MJCF) -->
<mujoco model="clearance">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <worldbody>
    <body name="base">
      <body name="l1">
        <inertial pos="0 0 0" mass="0.1" diaginertia="0.0001 0.0001 0.0001"/>
        <joint name="j1" type="hinge" axis="0 1 0" range="-1 1" actuatorfrcrange="-1 1"/>
        <body name="l2" pos="0.1 0 0">
          <inertial pos="0 0 0" mass="0.1" diaginertia="0.0001 0.0001 0.0001"/>
          <joint name="j2" type="hinge" axis="0 1 0" range="-1 1" actuatorfrcrange="-1 1"/>
        </body>
      </body>
      <body name="bar">
        <geom type="box" size="0.005 0.025 0.02" pos="0.05 0 0"/>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="t">
      <joint joint="j1" coef="0.01"/>
      <joint joint="j2" coef="0.01"/>
    </fixed>
  </tendon>
  <actuator>
    <motor name="t" tendon="t" gear="100" ctrlrange="0 inf" forcerange="0 inf"/>
  </actuator>
</mujoco>
