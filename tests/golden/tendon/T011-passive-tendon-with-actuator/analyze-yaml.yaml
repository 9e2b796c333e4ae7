A: []
A_rot: []
A_rows: []
M: []
allowed_motions:
  - [-1.0, 1.0]
complete: true
constraints:
  - [1.0, 1.0]
controllability:
  motions: 1
  rank: 0
controllable: false
diagnostics:
  - code: "T014"
    column: 3
    line: 13
    message: "the mechanism is not controllable: no admissible inputs resist the joint motion j1 = -1, j2 = 1"
    severity: "error"
  - code: "T011"
    column: 5
    line: 18
    message: "tendon `t` starts on a fixed pulley, so it is passive, but it has an actuator"
    severity: "error"
dof: 1
dof_count:
  pair_rank: 1
  paper_F: 1
  turning_pairs: 2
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
  B: []
  R: [0.0, 0.0]
factorization_rot:
  B: []
  R: [0.0, 0.0]
file: "tests/bad/tendon/T011-passive-tendon-with-actuator.urdf"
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
    - axes: ["j1", "j2"]
      carrier: "l1"
      from: "base"
      kind: "double"
      pulleys: ["p1", "p2"]
      tendons: ["t"]
      to: "l2"
  f_circuits:
    - pulleys: ["p1", "p2"]
      transfer_vertex: "l1"
      vertices: ["base", "l1", "l2"]
  paper_F: 1
  vertices:
    - kind: "link"
      name: "base"
    - kind: "link"
      name: "l1"
    - kind: "link"
      name: "l2"
inverse:
  kind: "pseudo_inverse"
  matrix:
    - []
    - []
joints: ["j1", "j2"]
open_tendon_rule:
  joints: 1
  open_tendons: 0
  satisfied: false
rank: 0
robot: "r"
tendons: []
tension_null_space: []
uncontrollable_direction: [-1.0, 1.0]
version: 1
