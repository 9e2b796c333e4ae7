capstan_coupling_controller:
  ros__parameters:
    A:
      cols: 3
      data: [0.01, 0.008, 0.0, 0.01, -0.008, 0.0, -0.01, 0.008, 0.006, -0.01, -0.008, -0.006]
      rows: 4
    A_rot:
      cols: 3
      data: [1.0, 0.8, 0.0, 1.0, -0.8, 0.0, 1.0, -0.8, -0.6, 1.0, 0.8, 0.6]
      rows: 4
    A_rot_inverse:
      cols: 4
      data: [0.25000000000000006, 0.2500000000000001, 0.25000000000000006, 0.25000000000000006, 0.6250000000000001, -0.6250000000000001, 2.081668171172168e-16, -6.938893903907227e-17, -0.8333333333333337, 0.8333333333333337, -0.8333333333333337, 0.8333333333333334]
      rows: 3
    B:
      cols: 3
      data: [1.0, 1.0, 0.0, 1.0, -1.0, 0.0, -1.0, 1.0, 1.0, -1.0, -1.0, -1.0]
      rows: 4
    R: [0.01, 0.008, 0.006]
    actuator_kinds: ["open", "open", "open", "open"]
    actuators: ["m1", "m2", "m3", "m4"]
    capstan_version: 1
    constraints:
      cols: 3
      rows: 0
    joint_spring_reference: [0.0, 0.0, 0.0]
    joint_stiffness: [0.0, 0.0, 0.0]
    joints: ["j1", "j2", "j3"]
    reductions: [1.0, 1.0, 1.0, 1.0]
    restrained: true
    tension_limits: [40.0, 40.0, 40.0, 40.0]
    tension_null_space:
      cols: 1
      data: [1.0, 1.0, 1.0, 1.0]
      rows: 4
