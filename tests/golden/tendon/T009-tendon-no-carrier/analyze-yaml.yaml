A: []
A_rot: []
complete: false
constraints: []
controllable: null
diagnostics:
  - code: "T009"
    column: 5
    line: 17
    message: "tendon `t`: pulleys `p2` and `p1` have no carrier: they are listed distal first"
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
file: "tests/bad/tendon/T009-tendon-no-carrier.urdf"
graph: null
joints: []
robot: "r"
tendons: []
version: 1
