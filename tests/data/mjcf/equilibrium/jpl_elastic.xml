<!-- Hand-written after docs/mjcf-equilibrium.md: the Stanford/JPL finger (spec section 4) with four
     elastic open tendons, each pulled by a position actuator (kp = tendon stiffness), and no springs:
     the tendons' stiffness alone restrains it. A = [R4 R2 0; R5 -R2 0; -R6 R8 R3; -R7 -R8 -R3],
     R4..R7 = 0.010, R2 = R8 = 0.008, R3 = 0.006. -->
<mujoco model="jpl_elastic">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <worldbody>
    <body name="base">
      <body name="link1" pos="0 0 0.05">
        <inertial pos="0 0 0.05" mass="0.2" diaginertia="0.000177917 0.000177917 2.25e-05"/>
        <joint name="j1" type="hinge" axis="0 0 1" range="-1.5 1.5" damping="0.01"/>
        <body name="link2" pos="0 0 0.1">
          <inertial pos="0.1 0 0" mass="0.2" diaginertia="2.25e-05 0.000677917 0.000677917"/>
          <joint name="j2" type="hinge" axis="0 1 0" range="-1.5 1.5" damping="0.01"/>
          <body name="link3" pos="0.2 0 0">
            <inertial pos="0.075 0 0" mass="0.2" diaginertia="2.25e-05 0.00038625 0.00038625"/>
            <joint name="j3" type="hinge" axis="0 1 0" range="-1.5 1.5" damping="0.005"/>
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
    <position name="m1" tendon="t1" kp="2000" forcerange="0 inf"/>
    <position name="m2" tendon="t2" kp="2000" forcerange="0 inf"/>
    <position name="m3" tendon="t3" kp="1000" forcerange="0 inf"/>
    <position name="m4" tendon="t4" kp="1000" forcerange="0 inf"/>
  </actuator>
</mujoco>
