capstan_coupling_controller:
  ros__parameters:
    A:
      cols: 2
      data: [0.009, 0.006]
      rows: 1
    A_rot:
      cols: 2
      data: [1.0, 0.6666666666666667]
      rows: 1
    A_rot_inverse:
      cols: 1
      data: [0.6923076923076924, 0.46153846153846173]
      rows: 2
    B:
      cols: 2
      data: [1.0, 1.0]
      rows: 1
    G:
      cols: 1
      data: [0.15, 0.2]
      rows: 2
    H:
      cols: 1
      data: [58.823529411764696, 78.43137254901961]
      rows: 2
    R: [0.009, 0.006]
    actuator_kinds: ["open"]
    actuators: ["flexor_motor"]
    capstan_version: 1
    constraints:
      cols: 2
      rows: 0
    joint_spring_reference: [0.0, 0.0]
    joint_stiffness: [0.06, 0.03]
    joints: ["j1", "j2"]
    reductions: [1.0]
    restrained: true
    tension_limits: [7.0]
    tension_null_space:
      cols: 0
      rows: 1
