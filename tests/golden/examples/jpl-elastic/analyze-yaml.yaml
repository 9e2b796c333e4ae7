A:
  - [0.01, 0.008, 0.0]
  - [0.01, -0.008, 0.0]
  - [-0.01, 0.008, 0.006]
  - [-0.01, -0.008, -0.006]
A_rot:
  - [1.0, 0.8, 0.0]
  - [1.0, -0.8, 0.0]
  - [1.0, -0.8, -0.6]
  - [1.0, 0.8, 0.6]
A_rows: ["t1", "t2", "t3", "t4"]
M:
  - [0.01, 0.008, 0.0]
  - [0.01, -0.008, 0.0]
  - [-0.01, 0.008, 0.006]
  - [-0.01, -0.008, -0.006]
allowed_motions: null
complete: true
constraints: []
controllability:
  motions: 3
  rank: 3
controllable: true
diagnostics: []
dof: 3
dof_count:
  pair_rank: 5
  paper_F: 3
  turning_pairs: 8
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
        - a: 0.0
          alpha: 1.5707963267948966
          d: 0.0
          joint: "j2"
          theta: 3.141592653589793
          type: "revolute"
        - a: 0.2
          alpha: 0.0
          d: 0.0
          joint: "j3"
          theta: 0.0
          type: "revolute"
      tip: "link3"
factorization:
  B:
    - [1.0, 1.0, 0.0]
    - [1.0, -1.0, 0.0]
    - [-1.0, 1.0, 1.0]
    - [-1.0, -1.0, -1.0]
  R: [0.01, 0.008, 0.006]
factorization_rot:
  B:
    - [1.0, 1.0, 0.0]
    - [1.0, -1.0, 0.0]
    - [1.0, -1.0, -1.0]
    - [1.0, 1.0, 1.0]
  R: [1.0, 0.8, 0.6]
file: "examples/jpl-elastic.urdf"
graph:
  edges:
    - axis: "j1"
      from: "base"
      kind: "thin"
      to: "link1"
    - axis: "j2"
      from: "link1"
      kind: "thin"
      to: "link2"
    - axis: "j3"
      from: "link2"
      kind: "thin"
      to: "link3"
    - axis: "j1"
      from: "base"
      kind: "thin"
      to: "p4"
    - axis: "j1"
      from: "base"
      kind: "thin"
      to: "p5"
    - axis: "j1"
      from: "base"
      kind: "thin"
      to: "p6"
    - axis: "j1"
      from: "base"
      kind: "thin"
      to: "p7"
    - axis: "j2"
      from: "link1"
      kind: "thin"
      to: "p8"
    - axes: ["j1", "j2"]
      carrier: "link1"
      from: "p4"
      kind: "double"
      pulleys: ["p4", "p2"]
      tendons: ["t1"]
      to: "link2"
    - axes: ["j1", "j2"]
      carrier: "link1"
      from: "p5"
      kind: "heavy"
      pulleys: ["p5", "p2"]
      tendons: ["t2"]
      to: "link2"
    - axes: ["j1", "j2"]
      carrier: "link1"
      from: "p6"
      kind: "heavy"
      pulleys: ["p6", "p8"]
      tendons: ["t3"]
      to: "p8"
    - axes: ["j2", "j3"]
      carrier: "link2"
      from: "p8"
      kind: "double"
      pulleys: ["p8", "p3"]
      tendons: ["t3", "t4"]
      to: "link3"
    - axes: ["j1", "j2"]
      carrier: "link1"
      from: "p7"
      kind: "double"
      pulleys: ["p7", "p8"]
      tendons: ["t4"]
      to: "p8"
  f_circuits:
    - pulleys: ["p4", "p2"]
      transfer_vertex: "link1"
      vertices: ["p4", "base", "link1", "link2"]
    - pulleys: ["p5", "p2"]
      transfer_vertex: "link1"
      vertices: ["p5", "base", "link1", "link2"]
    - pulleys: ["p6", "p8"]
      transfer_vertex: "link1"
      vertices: ["p6", "base", "link1", "p8"]
    - pulleys: ["p8", "p3"]
      transfer_vertex: "link2"
      vertices: ["p8", "link1", "link2", "link3"]
    - pulleys: ["p7", "p8"]
      transfer_vertex: "link1"
      vertices: ["p7", "base", "link1", "p8"]
  paper_F: 3
  vertices:
    - kind: "link"
      name: "base"
    - kind: "link"
      name: "link1"
    - kind: "link"
      name: "link2"
    - kind: "link"
      name: "link3"
    - kind: "idler"
      name: "p4"
    - kind: "idler"
      name: "p5"
    - kind: "idler"
      name: "p6"
    - kind: "idler"
      name: "p7"
    - kind: "idler"
      name: "p8"
inverse:
  kind: "pseudo_inverse"
  matrix:
    - [0.25000000000000006, 0.2500000000000001, 0.25000000000000006, 0.25000000000000006]
    - [0.6250000000000001, -0.6250000000000001, 2.081668171172168e-16, -6.938893903907227e-17]
    - [-0.8333333333333337, 0.8333333333333337, -0.8333333333333337, 0.8333333333333334]
joints: ["j1", "j2", "j3"]
open_tendon_rule:
  joints: 3
  open_tendons: 4
  satisfied: true
rank: 3
restrained: true
robot: "stanford_jpl_finger"
spring_motions: []
springs:
  - joint: "j1"
    rest: 0.0
    stiffness: 0.0
  - joint: "j2"
    rest: 0.0
    stiffness: 0.0
  - joint: "j3"
    rest: 0.0
    stiffness: 0.0
tendons:
  - kind: "open"
    name: "t1"
  - kind: "open"
    name: "t2"
  - kind: "open"
    name: "t3"
  - kind: "open"
    name: "t4"
tension_null_space:
  - [1.0, 1.0, 1.0, 1.0]
tensions: [1.0, 1.0, 1.0, 1.0]
underactuation: 0
version: 1
