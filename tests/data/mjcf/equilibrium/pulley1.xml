<!-- Hand-written after docs/mjcf-equilibrium.md: one continuous joint with a return spring
     (K = 0.5 N m/rad, rest 0.2 rad), an open inextensible tendon under a force actuator
     (pulley r = 0.01 (+) fixed to link1: A row 0.01, gear 1/0.01) and an endless elastic tendon
     (stiffness 1000 N/m) under a position actuator (r = 0.01 (-): A row -0.01). -->
<mujoco model="pulley1">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <worldbody>
    <body name="base">
      <body name="link1" pos="0 0 0.05">
        <inertial pos="0.05 0 0" mass="0.2" diaginertia="0.0001 0.0001 0.0001"/>
        <joint name="j1" type="hinge" axis="0 0 1" damping="0.01" stiffness="0.5" springref="0.2"/>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="pull"><joint joint="j1" coef="0.01"/></fixed>
    <fixed name="loop"><joint joint="j1" coef="-0.01"/></fixed>
  </tendon>
  <actuator>
    <motor name="pull" tendon="pull" gear="100" ctrlrange="0 inf" forcerange="0 inf"/>
    <position name="loop" tendon="loop" kp="1000"/>
  </actuator>
</mujoco>
