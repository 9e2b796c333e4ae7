name: yamlbot
mass: 2.5
list: [1, 2, 3]
nested:
  k: v
angle: !degrees 90
