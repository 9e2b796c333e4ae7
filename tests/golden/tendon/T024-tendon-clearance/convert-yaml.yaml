capstan_coupling_controller:
  ros__parameters:
    A:
      cols: 2
      data: [0.01, 0.01]
      rows: 1
    A_rot:
      cols: 2
      data: [1.0, 1.0]
      rows: 1
    A_rot_inverse:
      cols: 1
      data: [0.49999999999999994, 0.5000000000000001]
      rows: 2
    B:
      cols: 2
      data: [1.0, 1.0]
      rows: 1
    R: [0.01, 0.01]
    actuator_kinds: ["open"]
    actuators: ["t_actuator"]
    capstan_version: 1
    constraints:
      cols: 2
      rows: 0
    joints: ["j1", "j2"]
    reductions: [1.0]
    tension_limits: [-1.0]
    tension_null_space:
      cols: 0
      rows: 1
