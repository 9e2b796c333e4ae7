capstan_coupling_controller:
  ros__parameters:
    A:
      cols: 2
      data: [0.01, 0.01]
      rows: 1
    A_rot:
      cols: 2
      data: [1.0, 0.0, 0.0, 1.0, 1.0, 1.0]
      rows: 3
    A_rot_inverse:
      cols: 3
      data: [0.6666666666666667, -0.33333333333333354, 0.33333333333333337, -0.3333333333333335, 0.666666666666667, 0.33333333333333337]
      rows: 2
    B:
      cols: 2
      data: [1.0, 1.0]
      rows: 1
    R: [0.01, 0.01]
    actuator_kinds: ["drive", "drive", "open"]
    actuators: ["m1", "m2", "t_actuator"]
    capstan_version: 1
    constraints:
      cols: 2
      rows: 0
    joints: ["j1", "j2"]
    reductions: [1.0, 1.0, 1.0]
    tension_limits: [-1.0, -1.0, -1.0]
    tension_null_space:
      cols: 1
      data: [-0.01, -0.01, 1.0]
      rows: 3
