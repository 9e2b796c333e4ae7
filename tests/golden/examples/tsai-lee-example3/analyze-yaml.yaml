A:
  - [0.0131, 0.0113, 0.0, 0.0, 0.0, 0.0]
  - [0.0131, 0.0113, 0.0097, 0.0, 0.0, 0.0]
  - [0.0131, 0.0113, 0.0097, 0.0083, 0.0, 0.0]
  - [0.0131, 0.0113, 0.0097, -0.0083, -0.0071, 0.0]
  - [0.0131, 0.0113, -0.0097, -0.0083, -0.0071, 0.0059]
A_rot:
  - [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  - [1.0, 0.8625954198473281, 0.0, 0.0, 0.0, 0.0]
  - [1.0, 0.8625954198473281, 0.7404580152671756, 0.0, 0.0, 0.0]
  - [1.0, 0.8625954198473281, 0.7404580152671756, 0.6335877862595419, 0.0, 0.0]
  - [1.0, 0.8625954198473281, 0.7404580152671756, -0.6335877862595419, -0.5419847328244275, 0.0]
  - [1.0, 0.8625954198473281, -0.7404580152671756, -0.6335877862595419, -0.5419847328244275, 0.45038167938931295]
A_rows: ["t7", "t8", "t9", "t10", "t11"]
M:
  - [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  - [0.0131, 0.0113, 0.0, 0.0, 0.0, 0.0]
  - [0.0131, 0.0113, 0.0097, 0.0, 0.0, 0.0]
  - [0.0131, 0.0113, 0.0097, 0.0083, 0.0, 0.0]
  - [0.0131, 0.0113, 0.0097, -0.0083, -0.0071, 0.0]
  - [0.0131, 0.0113, -0.0097, -0.0083, -0.0071, 0.0059]
allowed_motions: null
complete: true
constraints: []
controllability:
  motions: 6
  rank: 6
controllable: true
diagnostics: []
dof: 6
dof_count:
  pair_rank: 15
  paper_F: 6
  turning_pairs: 21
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
        - a: 0.0
          alpha: 1.5707963267948966
          d: 0.0
          joint: "j2"
          theta: 3.141592653589793
          type: "revolute"
        - a: 0.25
          alpha: 0.0
          d: 0.0
          joint: "j3"
          theta: 1.5707963267948966
          type: "revolute"
        - a: 0.0
          alpha: 1.5707963267948966
          d: 0.25
          joint: "j4"
          theta: 3.141592653589793
          type: "revolute"
        - a: 0.0
          alpha: 1.5707963267948966
          d: 0.0
          joint: "j5"
          theta: 3.141592653589793
          type: "revolute"
        - a: 0.0
          alpha: 1.5707963267948966
          d: 0.0
          joint: "j6"
          theta: 0.0
          type: "revolute"
      tip: "link6"
factorization:
  B:
    - [1.0, 1.0, 0.0, 0.0, 0.0, 0.0]
    - [1.0, 1.0, 1.0, 0.0, 0.0, 0.0]
    - [1.0, 1.0, 1.0, 1.0, 0.0, 0.0]
    - [1.0, 1.0, 1.0, -1.0, -1.0, 0.0]
    - [1.0, 1.0, -1.0, -1.0, -1.0, 1.0]
  R: [0.0131, 0.0113, 0.0097, 0.0083, 0.0071, 0.0059]
factorization_rot:
  B:
    - [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    - [1.0, 1.0, 0.0, 0.0, 0.0, 0.0]
    - [1.0, 1.0, 1.0, 0.0, 0.0, 0.0]
    - [1.0, 1.0, 1.0, 1.0, 0.0, 0.0]
    - [1.0, 1.0, 1.0, -1.0, -1.0, 0.0]
    - [1.0, 1.0, -1.0, -1.0, -1.0, 1.0]
  R: [1.0, 0.8625954198473281, 0.7404580152671756, 0.6335877862595419, 0.5419847328244275, 0.45038167938931295]
file: "examples/tsai-lee-example3.urdf"
graph:
  edges:
    - axis: "j1"
      from: "base"
      kind: "thin"
      to: "link1"
    - axis: "j2"
      from: "link1"
      kind: "thin"
      to: "link2"
    - axis: "j3"
      from: "link2"
      kind: "thin"
      to: "link3"
    - axis: "j4"
      from: "link3"
      kind: "thin"
      to: "link4"
    - axis: "j5"
      from: "link4"
      kind: "thin"
      to: "link5"
    - axis: "j6"
      from: "link5"
      kind: "thin"
      to: "link6"
    - axis: "j1"
      from: "base"
      kind: "thin"
      to: "p7"
    - axis: "j1"
      from: "base"
      kind: "thin"
      to: "p8"
    - axis: "j1"
      from: "base"
      kind: "thin"
      to: "p9"
    - axis: "j1"
      from: "base"
      kind: "thin"
      to: "p10"
    - axis: "j1"
      from: "base"
      kind: "thin"
      to: "p11"
    - axis: "j2"
      from: "link1"
      kind: "thin"
      to: "p12"
    - axis: "j2"
      from: "link1"
      kind: "thin"
      to: "p13"
    - axis: "j2"
      from: "link1"
      kind: "thin"
      to: "p14"
    - axis: "j2"
      from: "link1"
      kind: "thin"
      to: "p15"
    - axis: "j3"
      from: "link2"
      kind: "thin"
      to: "p16"
    - axis: "j3"
      from: "link2"
      kind: "thin"
      to: "p17"
    - axis: "j3"
      from: "link2"
      kind: "thin"
      to: "p18"
    - axis: "j4"
      from: "link3"
      kind: "thin"
      to: "p19"
    - axis: "j4"
      from: "link3"
      kind: "thin"
      to: "p20"
    - axis: "j5"
      from: "link4"
      kind: "thin"
      to: "p21"
    - axes: ["j1", "j2"]
      carrier: "link1"
      from: "p7"
      kind: "double"
      pulleys: ["p7", "p2"]
      tendons: ["t7"]
      to: "link2"
    - axes: ["j1", "j2"]
      carrier: "link1"
      from: "p8"
      kind: "double"
      pulleys: ["p8", "p12"]
      tendons: ["t8"]
      to: "p12"
    - axes: ["j2", "j3"]
      carrier: "link2"
      from: "p12"
      kind: "double"
      pulleys: ["p12", "p3"]
      tendons: ["t8"]
      to: "link3"
    - axes: ["j1", "j2"]
      carrier: "link1"
      from: "p9"
      kind: "double"
      pulleys: ["p9", "p13"]
      tendons: ["t9"]
      to: "p13"
    - axes: ["j2", "j3"]
      carrier: "link2"
      from: "p13"
      kind: "double"
      pulleys: ["p13", "p16"]
      tendons: ["t9"]
      to: "p16"
    - axes: ["j3", "j4"]
      carrier: "link3"
      from: "p16"
      kind: "double"
      pulleys: ["p16", "p4"]
      tendons: ["t9"]
      to: "link4"
    - axes: ["j1", "j2"]
      carrier: "link1"
      from: "p10"
      kind: "double"
      pulleys: ["p10", "p14"]
      tendons: ["t10"]
      to: "p14"
    - axes: ["j2", "j3"]
      carrier: "link2"
      from: "p14"
      kind: "double"
      pulleys: ["p14", "p17"]
      tendons: ["t10"]
      to: "p17"
    - axes: ["j3", "j4"]
      carrier: "link3"
      from: "p17"
      kind: "heavy"
      pulleys: ["p17", "p19"]
      tendons: ["t10"]
      to: "p19"
    - axes: ["j4", "j5"]
      carrier: "link4"
      from: "p19"
      kind: "double"
      pulleys: ["p19", "p5"]
      tendons: ["t10"]
      to: "link5"
    - axes: ["j1", "j2"]
      carrier: "link1"
      from: "p11"
      kind: "double"
      pulleys: ["p11", "p15"]
      tendons: ["t11"]
      to: "p15"
    - axes: ["j2", "j3"]
      carrier: "link2"
      from: "p15"
      kind: "heavy"
      pulleys: ["p15", "p18"]
      tendons: ["t11"]
      to: "p18"
    - axes: ["j3", "j4"]
      carrier: "link3"
      from: "p18"
      kind: "double"
      pulleys: ["p18", "p20"]
      tendons: ["t11"]
      to: "p20"
    - axes: ["j4", "j5"]
      carrier: "link4"
      from: "p20"
      kind: "double"
      pulleys: ["p20", "p21"]
      tendons: ["t11"]
      to: "p21"
    - axes: ["j5", "j6"]
      carrier: "link5"
      from: "p21"
      kind: "heavy"
      pulleys: ["p21", "p6"]
      tendons: ["t11"]
      to: "link6"
  f_circuits:
    - pulleys: ["p7", "p2"]
      transfer_vertex: "link1"
      vertices: ["p7", "base", "link1", "link2"]
    - pulleys: ["p8", "p12"]
      transfer_vertex: "link1"
      vertices: ["p8", "base", "link1", "p12"]
    - pulleys: ["p12", "p3"]
      transfer_vertex: "link2"
      vertices: ["p12", "link1", "link2", "link3"]
    - pulleys: ["p9", "p13"]
      transfer_vertex: "link1"
      vertices: ["p9", "base", "link1", "p13"]
    - pulleys: ["p13", "p16"]
      transfer_vertex: "link2"
      vertices: ["p13", "link1", "link2", "p16"]
    - pulleys: ["p16", "p4"]
      transfer_vertex: "link3"
      vertices: ["p16", "link2", "link3", "link4"]
    - pulleys: ["p10", "p14"]
      transfer_vertex: "link1"
      vertices: ["p10", "base", "link1", "p14"]
    - pulleys: ["p14", "p17"]
      transfer_vertex: "link2"
      vertices: ["p14", "link1", "link2", "p17"]
    - pulleys: ["p17", "p19"]
      transfer_vertex: "link3"
      vertices: ["p17", "link2", "link3", "p19"]
    - pulleys: ["p19", "p5"]
      transfer_vertex: "link4"
      vertices: ["p19", "link3", "link4", "link5"]
    - pulleys: ["p11", "p15"]
      transfer_vertex: "link1"
      vertices: ["p11", "base", "link1", "p15"]
    - pulleys: ["p15", "p18"]
      transfer_vertex: "link2"
      vertices: ["p15", "link1", "link2", "p18"]
    - pulleys: ["p18", "p20"]
      transfer_vertex: "link3"
      vertices: ["p18", "link2", "link3", "p20"]
    - pulleys: ["p20", "p21"]
      transfer_vertex: "link4"
      vertices: ["p20", "link3", "link4", "p21"]
    - pulleys: ["p21", "p6"]
      transfer_vertex: "link5"
      vertices: ["p21", "link4", "link5", "link6"]
  paper_F: 6
  vertices:
    - kind: "link"
      name: "base"
    - kind: "link"
      name: "link1"
    - kind: "link"
      name: "link2"
    - kind: "link"
      name: "link3"
    - kind: "link"
      name: "link4"
    - kind: "link"
      name: "link5"
    - kind: "link"
      name: "link6"
    - kind: "idler"
      name: "p7"
    - kind: "idler"
      name: "p8"
    - kind: "idler"
      name: "p9"
    - kind: "idler"
      name: "p10"
    - kind: "idler"
      name: "p11"
    - kind: "idler"
      name: "p12"
    - kind: "idler"
      name: "p13"
    - kind: "idler"
      name: "p14"
    - kind: "idler"
      name: "p15"
    - kind: "idler"
      name: "p16"
    - kind: "idler"
      name: "p17"
    - kind: "idler"
      name: "p18"
    - kind: "idler"
      name: "p19"
    - kind: "idler"
      name: "p20"
    - kind: "idler"
      name: "p21"
inverse:
  kind: "inverse"
  matrix:
    - [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    - [-1.1592920353982303, 1.1592920353982303, 0.0, 0.0, 0.0, 0.0]
    - [0.0, -1.3505154639175259, 1.3505154639175259, 0.0, 0.0, 0.0]
    - [0.0, 0.0, -1.5783132530120483, 1.5783132530120483, 0.0, 0.0]
    - [0.0, 0.0, 3.6901408450704225, -1.8450704225352113, -1.8450704225352113, 0.0]
    - [0.0, -4.4406779661016955, 4.4406779661016955, 0.0, -2.2203389830508478, 2.2203389830508478]
joints: ["j1", "j2", "j3", "j4", "j5", "j6"]
open_tendon_rule: null
rank: 6
robot: "six_dof"
tendons:
  - kind: "drive"
    name: "m1"
  - kind: "endless"
    name: "t7"
  - kind: "endless"
    name: "t8"
  - kind: "endless"
    name: "t9"
  - kind: "endless"
    name: "t10"
  - kind: "endless"
    name: "t11"
tension_null_space: []
tensions: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
version: 1
