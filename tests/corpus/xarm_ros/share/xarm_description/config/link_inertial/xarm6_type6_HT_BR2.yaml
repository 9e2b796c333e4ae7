link1:
  inertia:
    ixx: 0.0058562
    ixy: -1.79e-05
    ixz: 3.55e-06
    iyy: 0.0050316
    iyz: -0.000888336
    izz: 0.003536652
  mass: 2.3814
  origin:
    x: 0.00022
    y: 0.02951
    z: -0.0124
link2:
  inertia:
    ixx: 0.028315776
    ixy: 0.005
    ixz: 0.00066546
    iyy: 0.0058
    iyz: -0.0045741
    izz: 0.0273447
  mass: 2.2675
  origin:
    x: 0.03881
    y: -0.22783
    z: 0.03496
link3:
  inertia:
    ixx: 0.0063483
    ixy: -0.0015397
    ixz: 0.00096858
    iyy: 0.00379758
    iyz: 0.00186567
    izz: 0.00595768
  mass: 1.875
  origin:
    x: 0.07041
    y: 0.11631
    z: 0.0107
link4:
  inertia:
    ixx: 0.004896
    ixy: -6.925e-06
    ixz: -1.418e-05
    iyy: 0.00445694
    iyz: -0.00023186
    izz: 0.00134332
  mass: 1.3192
  origin:
    x: -0.00018
    y: 0.01798
    z: -0.02291
link5:
  inertia:
    ixx: 0.00146378
    ixy: -0.000450624
    ixz: 0.000284306
    iyy: 0.00184192
    iyz: 0.000130866
    izz: 0.002333524
  mass: 1.33854
  origin:
    x: 0.0651
    y: 0.03096
    z: 0.00315
link6:
  inertia:
    ixx: 9.3e-05
    ixy: -0.0
    ixz: -0.0
    iyy: 5.87e-05
    iyz: -3.6e-06
    izz: 0.000132
  mass: 0.17
  origin:
    x: 0
    y: -0.00677
    z: -0.01098
