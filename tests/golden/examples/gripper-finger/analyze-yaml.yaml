A:
  - [0.01, 0.008, 0.006]
A_rot:
  - [1.0, 0.8, 0.6]
A_rows: ["flexor"]
M:
  - [0.01, 0.008, 0.006]
allowed_motions: null
complete: true
compliance:
  - [0.125]
  - [0.16000000000000003]
  - [0.2]
constraints: []
controllability:
  motions: 3
  rank: 1
controllable: false
diagnostics: []
dof: 3
dof_count:
  pair_rank: 2
  paper_F: 3
  turning_pairs: 5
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
        - a: 0.055
          alpha: 0.0
          d: 0.0
          joint: "j2"
          theta: 0.0
          type: "revolute"
        - a: 0.04
          alpha: 0.0
          d: 0.0
          joint: "j3"
          theta: 0.0
          type: "revolute"
      tip: "fingertip"
factorization:
  B:
    - [1.0, 1.0, 1.0]
  R: [0.01, 0.008, 0.006]
factorization_rot:
  B:
    - [1.0, 1.0, 1.0]
  R: [1.0, 0.8, 0.6]
file: "examples/gripper-finger.urdf"
graph:
  edges:
    - axis: "j1"
      from: "base"
      kind: "thin"
      to: "phalanx1"
    - axis: "j2"
      from: "phalanx1"
      kind: "thin"
      to: "phalanx2"
    - axis: "j3"
      from: "phalanx2"
      kind: "thin"
      to: "fingertip"
    - axis: "j1"
      from: "base"
      kind: "thin"
      to: "idler1"
    - axis: "j2"
      from: "phalanx1"
      kind: "thin"
      to: "idler2"
    - axes: ["j1", "j2"]
      carrier: "phalanx1"
      from: "idler1"
      kind: "double"
      pulleys: ["idler1", "idler2"]
      tendons: ["flexor"]
      to: "idler2"
    - axes: ["j2", "j3"]
      carrier: "phalanx2"
      from: "idler2"
      kind: "double"
      pulleys: ["idler2", "tip_pulley"]
      tendons: ["flexor"]
      to: "fingertip"
  f_circuits:
    - pulleys: ["idler1", "idler2"]
      transfer_vertex: "phalanx1"
      vertices: ["idler1", "base", "phalanx1", "idler2"]
    - pulleys: ["idler2", "tip_pulley"]
      transfer_vertex: "phalanx2"
      vertices: ["idler2", "phalanx1", "phalanx2", "fingertip"]
  paper_F: 3
  vertices:
    - kind: "link"
      name: "base"
    - kind: "link"
      name: "phalanx1"
    - kind: "link"
      name: "phalanx2"
    - kind: "link"
      name: "fingertip"
    - kind: "idler"
      name: "idler1"
    - kind: "idler"
      name: "idler2"
inverse:
  kind: "pseudo_inverse"
  matrix:
    - [0.5000000000000002]
    - [0.4]
    - [0.30000000000000004]
joints: ["j1", "j2", "j3"]
open_tendon_rule:
  joints: 3
  open_tendons: 1
  satisfied: false
posture_map:
  - [33.51206434316354]
  - [42.89544235924933]
  - [53.61930294906166]
rank: 1
restrained: true
robot: "gripper_finger"
spring_motions:
  - [-0.8, 1.0, 0.0]
  - [-0.6, 0.0, 1.0]
springs:
  - joint: "j1"
    rest: 0.0
    stiffness: 0.08
  - joint: "j2"
    rest: 0.0
    stiffness: 0.05
  - joint: "j3"
    rest: 0.2
    stiffness: 0.03
tendons:
  - kind: "open"
    name: "flexor"
tension_null_space: []
uncontrollable_direction: [-0.8, 1.0, 0.0]
underactuation: 2
version: 1
