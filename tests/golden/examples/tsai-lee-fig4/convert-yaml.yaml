capstan_coupling_controller:
  ros__parameters:
    A:
      cols: 3
      data: [0.0123, 0.0087, 0.0061]
      rows: 1
    A_rot:
      cols: 3
      data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.7073170731707317, 0.4959349593495936]
      rows: 3
    A_rot_inverse:
      cols: 3
      data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, -2.0163934426229506, -1.426229508196721, 2.0163934426229506]
      rows: 3
    B:
      cols: 3
      data: [1.0, 1.0, 1.0]
      rows: 1
    R: [0.0123, 0.0087, 0.0061]
    actuator_kinds: ["drive", "drive", "endless"]
    actuators: ["m1", "m2", "m"]
    capstan_version: 1
    constraints:
      cols: 3
      rows: 0
    joints: ["j1", "j2", "j3"]
    reductions: [1.0, 1.0, 1.0]
    tension_limits: [-1.0, -1.0, -1.0]
    tension_null_space:
      cols: 0
      rows: 3
