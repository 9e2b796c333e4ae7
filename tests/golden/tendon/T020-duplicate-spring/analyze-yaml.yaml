A:
  - [0.01]
A_rot:
  - [1.0]
A_rows: ["t"]
M:
  - [0.01]
allowed_motions: null
complete: false
compliance:
  - [0.019999999999999997]
constraints: []
controllability:
  motions: 1
  rank: 1
controllable: false
diagnostics:
  - code: "T020"
    column: 26
    line: 10
    message: "joint `j1` has a second spring"
    severity: "error"
dof: 1
dof_count:
  pair_rank: 0
  paper_F: 1
  turning_pairs: 1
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
      tip: "l1"
factorization:
  B:
    - [1.0]
  R: [0.01]
factorization_rot:
  B:
    - [1.0]
  R: [1.0]
file: "tests/bad/tendon/T020-duplicate-spring.urdf"
graph:
  edges:
    - axis: "j1"
      from: "base"
      kind: "thin"
      to: "l1"
  f_circuits: []
  paper_F: 1
  vertices:
    - kind: "link"
      name: "base"
    - kind: "link"
      name: "l1"
inverse:
  kind: "inverse"
  matrix:
    - [1.0]
joints: ["j1"]
open_tendon_rule:
  joints: 1
  open_tendons: 1
  satisfied: false
posture_map:
  - [100.0]
rank: 1
restrained: true
robot: "r"
spring_motions:
  - [1.0]
springs:
  - joint: "j1"
    rest: 0.0
    stiffness: 0.5
tendons:
  - kind: "open"
    name: "t"
tension_null_space: []
uncontrollable_direction: [1.0]
underactuation: 0
version: 1
