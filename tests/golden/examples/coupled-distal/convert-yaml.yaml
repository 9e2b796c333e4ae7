capstan_coupling_controller:
  ros__parameters:
    A:
      cols: 3
      data: [0.01, 0.0, 0.0, 0.0, 0.007, 0.005]
      rows: 2
    A_rot:
      cols: 3
      data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.7142857142857143]
      rows: 2
    A_rot_inverse:
      cols: 2
      data: [1.0, 0.0, 0.0, 0.6621621621621624, 0.0, 0.472972972972973]
      rows: 3
    B:
      cols: 3
      data: [1.0, 0.0, 0.0, 0.0, 1.0, 1.0]
      rows: 2
    H:
      cols: 2
      data: [100.0, 0.0, 0.0, 70.7070707070707, 0.0, 101.010101010101]
      rows: 3
    R: [0.01, 0.007, 0.005]
    actuator_kinds: ["endless", "open"]
    actuators: ["knuckle_motor", "j0_motor"]
    capstan_version: 1
    constraints:
      cols: 3
      rows: 0
    joint_spring_reference: [0.0, 0.1, 0.1]
    joint_stiffness: [0.0, 0.04, 0.02]
    joints: ["j1", "j2", "j3"]
    reductions: [1.0, 1.0]
    restrained: true
    tension_limits: [0.4, 10.0]
    tension_null_space:
      cols: 0
      rows: 2
