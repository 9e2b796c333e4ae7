A: []
A_rot: []
complete: false
constraints: []
controllable: null
diagnostics:
  - code: "T006"
    column: 64
    line: 13
    message: "pulley `p1` is fixed to link `l2`, which is neither the parent nor the child of its joint `j1`"
    severity: "error"
  - code: "T008"
    column: 5
    line: 15
    message: "tendon `t` has a single wrap, on pulley `p1`, which is not fixed to its joint's child link"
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
file: "tests/bad/tendon/T006-pulley-fixed-to-not-on-joint.urdf"
graph: null
joints: []
robot: "r"
tendons: []
version: 1
