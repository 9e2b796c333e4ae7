A: []
A_rot: []
A_rows: []
M: []
allowed_motions: null
complete: false
constraints: []
controllability:
  motions: 0
  rank: 0
controllable: true
diagnostics:
  - code: "T004"
    column: 25
    line: 14
    message: "pulley name `p1` is used twice"
    severity: "error"
dof: 2
dof_count:
  pair_rank: 0
  paper_F: 2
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
  R: []
factorization_rot:
  B: []
  R: []
file: "tests/bad/tendon/T004-tendon-duplicate-name.urdf"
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
  f_circuits: []
  paper_F: 2
  vertices:
    - kind: "link"
      name: "base"
    - kind: "link"
      name: "l1"
    - kind: "link"
      name: "l2"
inverse:
  kind: "pseudo_inverse"
  matrix: []
joints: []
open_tendon_rule:
  joints: 0
  open_tendons: 0
  satisfied: false
rank: 0
robot: "r"
tendons: []
tension_null_space: []
tensions: []
version: 1
