A:
  - [0.0, 0.0]
A_rot:
  - [0.0, 0.0]
A_rows: ["t"]
M:
  - [0.0, 0.0]
allowed_motions: null
complete: true
constraints: []
controllability:
  motions: 2
  rank: 0
controllable: false
diagnostics:
  - code: "T014"
    column: 3
    line: 13
    message: "the mechanism is not controllable: no admissible inputs resist the joint motion j1 = 1, j2 = 0"
    severity: "error"
  - code: "T010"
    column: 5
    line: 17
    message: "open tendon `t` ends on idler `p2`: nothing anchors its end"
    severity: "error"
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
        - a: 0.1
          alpha: 0.0
          d: 0.0
          joint: "j2"
          theta: 0.0
          type: "revolute"
      tip: "l2"
factorization:
  B:
    - [0.0, 0.0]
  R: [0.01, 0.01]
factorization_rot:
  B:
    - [0.0, 0.0]
  R: [0.0, 0.0]
file: "tests/bad/tendon/T010-tendon-end-not-anchored.urdf"
graph:
  edges:
    - axis: "j1"
      from: "base"
      kind: "thin"
      to: "l1"
    - axis: "j2"
      from: "l1"
      kind: "thin"
      to: "l2"
    - axis: "j1"
      from: "base"
      kind: "thin"
      to: "p1"
    - axis: "j2"
      from: "l1"
      kind: "thin"
      to: "p2"
    - axes: ["j1", "j2"]
      carrier: "l1"
      from: "p1"
      kind: "double"
      pulleys: ["p1", "p2"]
      tendons: ["t"]
      to: "p2"
  f_circuits:
    - pulleys: ["p1", "p2"]
      transfer_vertex: "l1"
      vertices: ["p1", "base", "l1", "p2"]
  paper_F: 3
  vertices:
    - kind: "link"
      name: "base"
    - kind: "link"
      name: "l1"
    - kind: "link"
      name: "l2"
    - kind: "idler"
      name: "p1"
    - kind: "idler"
      name: "p2"
inverse:
  kind: "pseudo_inverse"
  matrix:
    - [0.0]
    - [0.0]
joints: ["j1", "j2"]
open_tendon_rule:
  joints: 2
  open_tendons: 1
  satisfied: false
rank: 0
robot: "r"
tendons:
  - kind: "open"
    name: "t"
tension_null_space:
  - [1.0]
uncontrollable_direction: [1.0, 0.0]
version: 1
