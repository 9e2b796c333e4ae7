<!-- written by capstan convert (MJCF) -->
<mujoco model="coupled_distal_finger">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <worldbody>
    <body name="palm">
      <inertial pos="-0.045 0 0" mass="0.3" diaginertia="0.00019625 0.000218125 0.000383125"/>
      <geom type="box" size="0.045 0.0425 0.0125" pos="-0.045 0 0"/>
      <geom type="box" size="0.045 0.0425 0.0125" pos="-0.045 0 0" contype="0" conaffinity="0" group="1" density="0"/>
      <body name="proximal">
        <inertial pos="0.0225 0 0" mass="0.0153" diaginertia="5.52713e-7 2.85823e-6 2.85823e-6"/>
        <joint name="j1" type="hinge" axis="0 1 0" range="-0.26 1.57" actuatorfrcrange="-2 2"/>
        <geom type="cylinder" size="0.0085 0.0225" pos="0.0225 0 0" quat="0.7071067811865476 0 0.7071067811865475 0"/>
        <geom type="cylinder" size="0.0085 0.0225" pos="0.0225 0 0" quat="0.7071067811865476 0 0.7071067811865475 0" contype="0" conaffinity="0" group="1" density="0"/>
        <body name="middle" pos="0.045 0 0">
          <inertial pos="0.0125 0 0" mass="0.0085" diaginertia="3.07063e-7 5.9624e-7 5.9624e-7"/>
          <joint name="j2" type="hinge" axis="0 1 0" range="0 1.57" actuatorfrcrange="-1 1" stiffness="0.04" springref="0.1"/>
          <geom type="cylinder" size="0.0085 0.0125" pos="0.0125 0 0" quat="0.7071067811865476 0 0.7071067811865475 0"/>
          <geom type="cylinder" size="0.0085 0.0125" pos="0.0125 0 0" quat="0.7071067811865476 0 0.7071067811865475 0" contype="0" conaffinity="0" group="1" density="0"/>
          <body name="distal" pos="0.025 0 0">
            <inertial pos="0.013 0 0" mass="0.0089" diaginertia="3.21513e-7 6.62123e-7 6.62123e-7"/>
            <joint name="j3" type="hinge" axis="0 1 0" range="0 1.57" actuatorfrcrange="-0.5 0.5" stiffness="0.02" springref="0.1"/>
            <geom type="cylinder" size="0.0085 0.013" pos="0.013 0 0" quat="0.7071067811865476 0 0.7071067811865475 0"/>
            <geom type="cylinder" size="0.0085 0.013" pos="0.013 0 0" quat="0.7071067811865476 0 0.7071067811865475 0" contype="0" conaffinity="0" group="1" density="0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="knuckle_loop">
      <joint joint="j1" coef="0.01"/>
    </fixed>
    <fixed name="j0_flexor">
      <joint joint="j2" coef="0.007"/>
      <joint joint="j3" coef="0.005"/>
    </fixed>
  </tendon>
  <actuator>
    <position name="knuckle_motor" tendon="knuckle_loop" kp="4000" forcerange="-40 40"/>
    <position name="j0_motor" tendon="j0_flexor" kp="2000" forcerange="0 10"/>
  </actuator>
</mujoco>
