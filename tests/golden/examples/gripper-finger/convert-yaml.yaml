capstan_coupling_controller:
  ros__parameters:
    A:
      cols: 3
      data: [0.01, 0.008, 0.006]
      rows: 1
    A_rot:
      cols: 3
      data: [1.0, 0.8, 0.6]
      rows: 1
    A_rot_inverse:
      cols: 1
      data: [0.5000000000000002, 0.4, 0.30000000000000004]
      rows: 3
    B:
      cols: 3
      data: [1.0, 1.0, 1.0]
      rows: 1
    G:
      cols: 1
      data: [0.125, 0.16000000000000003, 0.2]
      rows: 3
    H:
      cols: 1
      data: [33.51206434316354, 42.89544235924933, 53.61930294906166]
      rows: 3
    R: [0.01, 0.008, 0.006]
    actuator_kinds: ["open"]
    actuators: ["gripper_motor"]
    capstan_version: 1
    constraints:
      cols: 3
      rows: 0
    joint_spring_reference: [0.0, 0.0, 0.2]
    joint_stiffness: [0.08, 0.05, 0.03]
    joints: ["j1", "j2", "j3"]
    reductions: [1.0]
    restrained: true
    tension_limits: [8.0]
    tension_null_space:
      cols: 0
      rows: 1
