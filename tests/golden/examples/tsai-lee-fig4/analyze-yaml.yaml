A:
  - [0.0123, 0.0087, 0.0061]
A_rot:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [1.0, 0.7073170731707317, 0.4959349593495936]
A_rows: ["t"]
M:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0123, 0.0087, 0.0061]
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
  pair_rank: 2
  paper_F: 3
  turning_pairs: 5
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
    - [1.0, 1.0, 1.0]
  R: [0.0123, 0.0087, 0.0061]
factorization_rot:
  reason: "column `j2`: rows `m2` (1) and `t` (0.7073170731707317) differ in magnitude"
file: "examples/tsai-lee-fig4.urdf"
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
      to: "pj"
    - axis: "j2"
      from: "link1"
      kind: "thin"
      to: "pj1"
    - axes: ["j1", "j2"]
      carrier: "link1"
      from: "pj"
      kind: "double"
      pulleys: ["pj", "pj1"]
      tendons: ["t"]
      to: "pj1"
    - axes: ["j2", "j3"]
      carrier: "link2"
      from: "pj1"
      kind: "double"
      pulleys: ["pj1", "pj2"]
      tendons: ["t"]
      to: "link3"
  f_circuits:
    - pulleys: ["pj", "pj1"]
      transfer_vertex: "link1"
      vertices: ["pj", "base", "link1", "pj1"]
    - pulleys: ["pj1", "pj2"]
      transfer_vertex: "link2"
      vertices: ["pj1", "link1", "link2", "link3"]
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
      name: "pj"
    - kind: "idler"
      name: "pj1"
inverse:
  kind: "inverse"
  matrix:
    - [1.0, 0.0, 0.0]
    - [0.0, 1.0, 0.0]
    - [-2.0163934426229506, -1.426229508196721, 2.0163934426229506]
joints: ["j1", "j2", "j3"]
open_tendon_rule: null
rank: 3
robot: "fig4"
tendons:
  - kind: "drive"
    name: "m1"
  - kind: "drive"
    name: "m2"
  - kind: "endless"
    name: "t"
tension_null_space: []
tensions: [0.0, 0.0, 0.0]
version: 1
