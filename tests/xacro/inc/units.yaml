a: !radians 1
b: !degrees 180
c: !millimeters 5
d: !inches 1
