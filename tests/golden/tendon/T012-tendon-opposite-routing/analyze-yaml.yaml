A:
  - [0.01, 0.01]
  - [0.01, 0.01]
A_rot:
  - [1.0, 1.0]
  - [1.0, 1.0]
A_rows: ["a", "b"]
M:
  - [0.01, 0.01]
  - [0.01, 0.01]
allowed_motions:
  - [1.0, 0.0]
complete: true
constraints:
  - [0.0, 1.0]
controllability:
  motions: 1
  rank: 1
controllable: true
diagnostics:
  - code: "T012"
    column: 3
    line: 19
    message: "tendons `a` and `b` wrap pulleys `p1` → `p2` with opposite routing, which locks the joint"
    severity: "error"
dof: 1
dof_count:
  pair_rank: 2
  paper_F: 1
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
    - [1.0, 1.0]
  R: [0.01, 0.01]
factorization_rot:
  B:
    - [1.0, 1.0]
    - [1.0, 1.0]
  R: [1.0, 1.0]
file: "tests/bad/tendon/T012-tendon-opposite-routing.urdf"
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
      tendons: ["a"]
      to: "l2"
    - axes: ["j1", "j2"]
      carrier: "l1"
      from: "p1"
      kind: "heavy"
      pulleys: ["p1", "p2"]
      tendons: ["b"]
      to: "l2"
  f_circuits:
    - pulleys: ["p1", "p2"]
      transfer_vertex: "l1"
      vertices: ["p1", "base", "l1", "l2"]
    - pulleys: ["p1", "p2"]
      transfer_vertex: "l1"
      vertices: ["p1", "base", "l1", "l2"]
  paper_F: 1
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
    - [0.25, 0.25000000000000006]
    - [0.24999999999999994, 0.25000000000000006]
joints: ["j1", "j2"]
open_tendon_rule: null
rank: 1
robot: "r"
tendons:
  - kind: "endless"
    name: "a"
  - kind: "endless"
    name: "b"
tension_null_space:
  - [-1.0, 1.0]
tensions: [0.0, 0.0]
version: 1
