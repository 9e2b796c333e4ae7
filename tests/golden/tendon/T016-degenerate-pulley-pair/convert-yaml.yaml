capstan_coupling_controller:
  ros__parameters:
    A:
      cols: 2
      rows: 0
    A_rot:
      cols: 2
      rows: 0
    A_rot_inverse:
      cols: 0
      rows: 2
    B:
      cols: 2
      rows: 0
    R: [0.0, 0.0]
    actuator_kinds: []
    actuators: []
    capstan_version: 1
    constraints:
      cols: 2
      rows: 0
    joints: ["j1", "j2"]
    reductions: []
    tension_limits: []
    tension_null_space:
      cols: 0
      rows: 0
