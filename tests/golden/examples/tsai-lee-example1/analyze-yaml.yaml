A:
  - [0.0091, 0.0091, 0.0]
  - [0.0067, 0.0067, 0.0067]
A_rot:
  - [1.0, 0.0, 0.0]
  - [1.0, 1.0, 0.0]
  - [1.0, 1.0, 1.0]
A_rows: ["t4", "t5"]
M:
  - [1.0, 0.0, 0.0]
  - [0.0091, 0.0091, 0.0]
  - [0.0067, 0.0067, 0.0067]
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
  pair_rank: 3
  paper_F: 3
  turning_pairs: 6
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
  reason: "pulleys `p4` (0.0091) and `p5` (0.0067) on joint `j1` differ in radius"
factorization_rot:
  B:
    - [1.0, 0.0, 0.0]
    - [1.0, 1.0, 0.0]
    - [1.0, 1.0, 1.0]
  R: [1.0, 1.0, 1.0]
file: "examples/tsai-lee-example1.urdf"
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
    - axis: "j2"
      from: "link1"
      kind: "thin"
      to: "p6"
    - axes: ["j1", "j2"]
      carrier: "link1"
      from: "p4"
      kind: "double"
      pulleys: ["p4", "p2"]
      tendons: ["t4"]
      to: "link2"
    - axes: ["j1", "j2"]
      carrier: "link1"
      from: "p5"
      kind: "double"
      pulleys: ["p5", "p6"]
      tendons: ["t5"]
      to: "p6"
    - axes: ["j2", "j3"]
      carrier: "link2"
      from: "p6"
      kind: "double"
      pulleys: ["p6", "p3"]
      tendons: ["t5"]
      to: "link3"
  f_circuits:
    - pulleys: ["p4", "p2"]
      transfer_vertex: "link1"
      vertices: ["p4", "base", "link1", "link2"]
    - pulleys: ["p5", "p6"]
      transfer_vertex: "link1"
      vertices: ["p5", "base", "link1", "p6"]
    - pulleys: ["p6", "p3"]
      transfer_vertex: "link2"
      vertices: ["p6", "link1", "link2", "link3"]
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
inverse:
  kind: "inverse"
  matrix:
    - [1.0, 0.0, 0.0]
    - [-1.0, 1.0, 0.0]
    - [0.0, -1.0, 1.0]
joints: ["j1", "j2", "j3"]
open_tendon_rule: null
rank: 3
robot: "arm3"
tendons:
  - kind: "drive"
    name: "m1"
  - kind: "endless"
    name: "t4"
  - kind: "endless"
    name: "t5"
tension_null_space: []
tensions: [0.0, 0.0, 0.0]
version: 1
