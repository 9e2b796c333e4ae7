capstan_coupling_controller:
  ros__parameters:
    A:
      cols: 3
      data: [0.0091, 0.0091, 0.0, 0.0067, 0.0067, 0.0067]
      rows: 2
    A_rot:
      cols: 3
      data: [1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 1.0, 1.0, 1.0]
      rows: 3
    A_rot_inverse:
      cols: 3
      data: [1.0, 0.0, 0.0, -1.0, 1.0, 0.0, 0.0, -1.0, 1.0]
      rows: 3
    actuator_kinds: ["drive", "endless", "endless"]
    actuators: ["m1", "m4", "m5"]
    capstan_version: 1
    constraints:
      cols: 3
      rows: 0
    joints: ["j1", "j2", "j3"]
    reductions: [1.0, 1.0, 1.0]
    tension_limits: [-1.0, 2.0, 2.0]
    tension_null_space:
      cols: 0
      rows: 3
