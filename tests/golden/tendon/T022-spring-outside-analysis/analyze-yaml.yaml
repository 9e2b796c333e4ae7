A:
  - [0.01]
A_rot:
  - [1.0]
A_rows: ["t"]
M:
  - [0.01]
allowed_motions: null
complete: true
constraints: []
controllability:
  motions: 1
  rank: 1
controllable: false
diagnostics:
  - code: "T014"
    column: 3
    line: 8
    message: "the mechanism is not restrained: no admissible input and no spring resists the joint motion j1 = 1"
    severity: "error"
  - code: "T022"
    column: 26
    line: 13
    message: "the spring on `j2` acts on a joint no tendon or drive reaches: the analysis leaves it out"
    severity: "warning"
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
  B:
    - [1.0]
  R: [0.01]
factorization_rot:
  B:
    - [1.0]
  R: [1.0]
file: "tests/bad/tendon/T022-spring-outside-analysis.urdf"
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
restrained: false
robot: "r"
spring_motions:
  - [1.0]
springs:
  - joint: "j1"
    rest: 0.0
    stiffness: 0.0
tendons:
  - kind: "open"
    name: "t"
tension_null_space: []
uncontrollable_direction: [1.0]
underactuation: 0
unrestrained_direction: [1.0]
version: 1
