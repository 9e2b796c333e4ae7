A:
  - [0.01, 0.0, 0.0]
  - [0.0, 0.007, 0.005]
A_rot:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.7142857142857143]
A_rows: ["knuckle_loop", "j0_flexor"]
M:
  - [0.01, 0.0, 0.0]
  - [0.0, 0.007, 0.005]
allowed_motions: null
complete: true
constraints: []
controllability:
  motions: 3
  rank: 2
controllable: false
diagnostics: []
dof: 3
dof_count:
  pair_rank: 1
  paper_F: 3
  turning_pairs: 4
equivalent_chain:
  chains:
    - convention: "modified DH (Craig): a_{i-1}, alpha_{i-1}, d_i, theta_i at q = 0"
      rows:
        - a: 0.0
          alpha: 0.0
          d: 0.0
          joint: "j1"
          theta: 0.0
          type: "revolute"
        - a: 0.045
          alpha: 0.0
          d: 0.0
          joint: "j2"
          theta: 0.0
          type: "revolute"
        - a: 0.02500000000000001
          alpha: 0.0
          d: 0.0
          joint: "j3"
          theta: 0.0
          type: "revolute"
      tip: "distal"
factorization:
  B:
    - [1.0, 0.0, 0.0]
    - [0.0, 1.0, 1.0]
  R: [0.01, 0.007, 0.005]
factorization_rot:
  B:
    - [1.0, 0.0, 0.0]
    - [0.0, 1.0, 1.0]
  R: [1.0, 1.0, 0.7142857142857143]
file: "examples/coupled-distal.urdf"
graph:
  edges:
    - axis: "j1"
      from: "palm"
      kind: "thin"
      to: "proximal"
    - axis: "j2"
      from: "proximal"
      kind: "thin"
      to: "middle"
    - axis: "j3"
      from: "middle"
      kind: "thin"
      to: "distal"
    - axis: "j2"
      from: "proximal"
      kind: "thin"
      to: "middle_idler"
    - axes: ["j2", "j3"]
      carrier: "middle"
      from: "middle_idler"
      kind: "double"
      pulleys: ["middle_idler", "distal_pulley"]
      tendons: ["j0_flexor"]
      to: "distal"
  f_circuits:
    - pulleys: ["middle_idler", "distal_pulley"]
      transfer_vertex: "middle"
      vertices: ["middle_idler", "proximal", "middle", "distal"]
  paper_F: 3
  vertices:
    - kind: "link"
      name: "palm"
    - kind: "link"
      name: "proximal"
    - kind: "link"
      name: "middle"
    - kind: "link"
      name: "distal"
    - kind: "idler"
      name: "middle_idler"
inverse:
  kind: "pseudo_inverse"
  matrix:
    - [1.0, 0.0]
    - [0.0, 0.6621621621621624]
    - [0.0, 0.472972972972973]
joints: ["j1", "j2", "j3"]
open_tendon_rule: null
posture_map:
  - [100.0, 0.0]
  - [0.0, 70.7070707070707]
  - [0.0, 101.010101010101]
rank: 2
restrained: true
robot: "coupled_distal_finger"
spring_motions:
  - [0.0, -0.714285714286, 1.0]
springs:
  - joint: "j1"
    rest: 0.0
    stiffness: 0.0
  - joint: "j2"
    rest: 0.1
    stiffness: 0.04
  - joint: "j3"
    rest: 0.1
    stiffness: 0.02
tendons:
  - kind: "endless"
    name: "knuckle_loop"
  - kind: "open"
    name: "j0_flexor"
tension_null_space: []
uncontrollable_direction: [0.0, -0.714285714286, 1.0]
underactuation: 1
version: 1
