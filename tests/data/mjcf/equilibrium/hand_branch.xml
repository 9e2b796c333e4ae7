<!-- Hand-written after docs/mjcf-equilibrium.md: a branching mechanism. j0 (z) spreads link0, which
     carries a finger j1 -> j2 (y) and a thumb j3 (y).
     coupler: passive, pulley r=0.009 (+) fixed to link0 on j1, r=0.006 (-) fixed to link2 on j2:
       0.009 th1 - 0.006 th2 = 0, written as capstan writes C (reduced row echelon form).
     flexor: open, idler r=0.01 (+) on j1, r=0.007 (+) fixed to link2: A row (0, 0.01, 0.007, 0), force.
     thumb: endless, idler r=0.012 (+) on j0, r=0.01 (-) fixed to link3: A row (0.012, 0, 0, -0.01), force.
     m0: a drive on j0. springs: j0 K=0.2, j1 K=0.03 rest -0.1, j3 K=0.05 rest 0.2; none on j2. -->
<mujoco model="hand_branch">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <worldbody>
    <body name="palm">
      <body name="link0" pos="0 0 0.03">
        <inertial pos="0 0 0.02" mass="0.1" diaginertia="4e-05 4e-05 2e-05"/>
        <joint name="j0" type="hinge" axis="0 0 1" range="-1.5 1.5" damping="0.005" stiffness="0.2"/>
        <body name="link1" pos="0.02 0 0.04">
          <inertial pos="0 0 0.02" mass="0.02" diaginertia="2.7e-06 2.7e-06 4e-07"/>
          <joint name="j1" type="hinge" axis="0 1 0" range="-1.5 1.5" damping="0.002" stiffness="0.03" springref="-0.1"/>
          <body name="link2" pos="0 0 0.04">
            <inertial pos="0 0 0.015" mass="0.015" diaginertia="1.2e-06 1.2e-06 3e-07"/>
            <joint name="j2" type="hinge" axis="0 1 0" range="-1.5 1.5" damping="0.001"/>
          </body>
        </body>
        <body name="link3" pos="-0.02 0 0.02">
          <inertial pos="0 0 0.02" mass="0.02" diaginertia="2.7e-06 2.7e-06 4e-07"/>
          <joint name="j3" type="hinge" axis="1 0 0" range="-1.5 1.5" damping="0.002" stiffness="0.05" springref="0.2"/>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="flexor">
      <joint joint="j1" coef="0.01"/>
      <joint joint="j2" coef="0.007"/>
    </fixed>
    <fixed name="thumb">
      <joint joint="j0" coef="0.012"/>
      <joint joint="j3" coef="-0.01"/>
    </fixed>
    <fixed name="capstan_constraint_1">
      <joint joint="j1" coef="1"/>
      <joint joint="j2" coef="-0.6666666666666666"/>
    </fixed>
  </tendon>
  <equality>
    <tendon name="capstan_constraint_1_holds" tendon1="capstan_constraint_1" polycoef="0 0 0 0 0"/>
  </equality>
  <actuator>
    <motor name="m0" joint="j0"/>
    <motor name="flex" tendon="flexor" gear="100" ctrlrange="0 inf" forcerange="0 inf"/>
    <motor name="thumb" tendon="thumb" gear="83.33333333333333"/>
  </actuator>
</mujoco>
