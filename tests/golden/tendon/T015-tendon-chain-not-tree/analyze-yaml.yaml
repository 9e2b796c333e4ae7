A: []
A_rot: []
complete: false
constraints: []
controllable: null
diagnostics:
  - code: "U013"
    column: 15
    line: 6
    message: "2 links have no parent joint: base, stray"
    severity: "error"
  - code: "T015"
    column: 3
    line: 14
    message: "the tendon analysis needs one tree of links: links `base`, `stray` have no parent joint"
    severity: "error"
dof: null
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
file: "tests/bad/tendon/T015-tendon-chain-not-tree.urdf"
graph: null
joints: []
robot: "r"
tendons: []
version: 1
