A:
  - [0.01, 0.01]
A_rot:
  - [1.0, 1.0]
A_rows: ["t"]
M:
  - [0.01, 0.01]
allowed_motions: null
complete: true
constraints: []
controllability:
  motions: 2
  rank: 1
controllable: false
diagnostics:
  - code: "T014"
    column: 3
    line: 19
    message: "the mechanism is not controllable: no admissible inputs resist the joint motion j1 = -1, j2 = 1"
    severity: "error"
  - code: "T024"
    column: 3
    line: 21
    message: "tendon `t` passes through the collision geometry of link `bar` between pulleys `p1` and `p2` at the zero configuration"
    severity: "warning"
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
        - a: 0.1
          alpha: 0.0
          d: 0.0
          joint: "j2"
          theta: 0.0
          type: "revolute"
      tip: "l2"
factorization:
  B:
    - [1.0, 1.0]
  R: [0.01, 0.01]
factorization_rot:
  B:
    - [1.0, 1.0]
  R: [1.0, 1.0]
file: "tests/bad/tendon/T024-tendon-clearance.urdf"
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
    - axes: ["j1", "j2"]
      carrier: "l1"
      from: "p1"
      kind: "double"
      pulleys: ["p1", "p2"]
      tendons: ["t"]
      to: "l2"
  f_circuits:
    - pulleys: ["p1", "p2"]
      transfer_vertex: "l1"
      vertices: ["p1", "base", "l1", "l2"]
  paper_F: 2
  vertices:
    - kind: "link"
      name: "base"
    - kind: "link"
      name: "l1"
    - kind: "link"
      name: "l2"
    - kind: "idler"
      name: "p1"
inverse:
  kind: "pseudo_inverse"
  matrix:
    - [0.49999999999999994]
    - [0.5000000000000001]
joints: ["j1", "j2"]
open_tendon_rule:
  joints: 2
  open_tendons: 1
  satisfied: false
rank: 1
robot: "clearance"
tendons:
  - kind: "open"
    name: "t"
tension_null_space: []
uncontrollable_direction: [-1.0, 1.0]
version: 1
