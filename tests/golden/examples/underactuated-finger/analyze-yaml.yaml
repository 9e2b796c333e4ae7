A:
  - [0.009, 0.006]
A_rot:
  - [1.0, 0.6666666666666667]
A_rows: ["flexor"]
M:
  - [0.009, 0.006]
allowed_motions: null
complete: true
compliance:
  - [0.15]
  - [0.2]
constraints: []
controllability:
  motions: 2
  rank: 1
controllable: false
diagnostics: []
dof: 2
dof_count:
  pair_rank: 1
  paper_F: 2
  turning_pairs: 3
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
        - a: 0.05
          alpha: 0.0
          d: 0.0
          joint: "j2"
          theta: 0.0
          type: "revolute"
      tip: "distal"
factorization:
  B:
    - [1.0, 1.0]
  R: [0.009, 0.006]
factorization_rot:
  B:
    - [1.0, 1.0]
  R: [1.0, 0.6666666666666667]
file: "examples/underactuated-finger.urdf"
graph:
  edges:
    - axis: "j1"
      from: "palm"
      kind: "thin"
      to: "proximal"
    - axis: "j2"
      from: "proximal"
      kind: "thin"
      to: "distal"
    - axis: "j1"
      from: "palm"
      kind: "thin"
      to: "knuckle_idler"
    - axes: ["j1", "j2"]
      carrier: "proximal"
      from: "knuckle_idler"
      kind: "double"
      pulleys: ["knuckle_idler", "distal_pulley"]
      tendons: ["flexor"]
      to: "distal"
  f_circuits:
    - pulleys: ["knuckle_idler", "distal_pulley"]
      transfer_vertex: "proximal"
      vertices: ["knuckle_idler", "palm", "proximal", "distal"]
  paper_F: 2
  vertices:
    - kind: "link"
      name: "palm"
    - kind: "link"
      name: "proximal"
    - kind: "link"
      name: "distal"
    - kind: "idler"
      name: "knuckle_idler"
inverse:
  kind: "pseudo_inverse"
  matrix:
    - [0.6923076923076924]
    - [0.46153846153846173]
joints: ["j1", "j2"]
open_tendon_rule:
  joints: 2
  open_tendons: 1
  satisfied: false
posture_map:
  - [58.823529411764696]
  - [78.43137254901961]
rank: 1
restrained: true
robot: "underactuated_finger"
spring_motions:
  - [-0.666666666667, 1.0]
springs:
  - joint: "j1"
    rest: 0.0
    stiffness: 0.06
  - joint: "j2"
    rest: 0.0
    stiffness: 0.03
tendons:
  - kind: "open"
    name: "flexor"
tension_null_space: []
uncontrollable_direction: [-0.666666666667, 1.0]
underactuation: 1
version: 1
