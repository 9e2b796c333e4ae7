capstan_coupling_controller:
  ros__parameters:
    A:
      cols: 1
      data: [0.01]
      rows: 1
    A_rot:
      cols: 1
      data: [1.0]
      rows: 1
    A_rot_inverse:
      cols: 1
      data: [1.0]
      rows: 1
    B:
      cols: 1
      data: [1.0]
      rows: 1
    H:
      cols: 1
      data: [100.0]
      rows: 1
    R: [0.01]
    actuator_kinds: ["open"]
    actuators: ["t_actuator"]
    capstan_version: 1
    constraints:
      cols: 1
      rows: 0
    joint_spring_reference: [0.0]
    joint_stiffness: [0.0]
    joints: ["j1"]
    reductions: [1.0]
    restrained: false
    tension_limits: [-1.0]
    tension_null_space:
      cols: 0
      rows: 1
