<!-- Hand-written after docs/mjcf-equilibrium.md: an underactuated two-phalanx finger.
     flexor: open, inextensible, force actuator; idler r=0.01 (+) on j1, pulley r=0.008 (+) fixed to link2: A row (0.01, 0.008).
     extensor: open, elastic (stiffness 500 N/m), position actuator; r=0.01 (-), r=0.008 (-): A row (-0.01, -0.008).
     springs: j1 K=0.05 rest 0, j2 K=0.02 rest 0.1. -->
<mujoco model="finger2">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <worldbody>
    <body name="base">
      <body name="link1" pos="0 0 0.02">
        <inertial pos="0 0 0.02" mass="0.02" diaginertia="2.7e-06 2.7e-06 4e-07"/>
        <joint name="j1" type="hinge" axis="0 1 0" range="-1.5 1.5" damping="0.002" stiffness="0.05"/>
        <body name="link2" pos="0 0 0.04">
          <inertial pos="0 0 0.015" mass="0.015" diaginertia="1.2e-06 1.2e-06 3e-07"/>
          <joint name="j2" type="hinge" axis="0 1 0" range="-1.5 1.5" damping="0.001" stiffness="0.02" springref="0.1"/>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="flexor">
      <joint joint="j1" coef="0.01"/>
      <joint joint="j2" coef="0.008"/>
    </fixed>
    <fixed name="extensor">
      <joint joint="j1" coef="-0.01"/>
      <joint joint="j2" coef="-0.008"/>
    </fixed>
  </tendon>
  <actuator>
    <motor name="flex" tendon="flexor" gear="100" ctrlrange="0 inf" forcerange="0 inf"/>
    <position name="ext" tendon="extensor" kp="500" forcerange="0 inf"/>
  </actuator>
</mujoco>
