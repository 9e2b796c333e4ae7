exit: 1
<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="capstan" tests="5" failures="4" errors="3">
  <testsuite name="broken.urdf" tests="1" failures="1">
    <testcase name="U009 at 4:39" classname="broken.urdf">
      <failure message="joint `j` names child link `tool`, which is not defined" type="error">broken.urdf:4:39: U009 joint `j` names child link `tool`, which is not defined</failure>
    </testcase>
  </testsuite>
  <testsuite name="good.urdf" tests="1" failures="0">
    <testcase name="lint" classname="good.urdf"/>
  </testsuite>
  <testsuite name="nested/massless.urdf" tests="1" failures="1">
    <testcase name="U016 at 4:88" classname="nested/massless.urdf">
      <failure message="joint `j` has an axis of length 3, not 1" type="warning">nested/massless.urdf:4:88: U016 joint `j` has an axis of length 3, not 1</failure>
    </testcase>
  </testsuite>
  <testsuite name="suppressed.urdf" tests="2" failures="2">
    <testcase name="U024 at 7:32" classname="suppressed.urdf">
      <failure message="link `other`: inertia principal moments 1.000000e-1, 1.000000e-1, 5.000000e-1 violate the triangle inequality (1.000000e-1 + 1.000000e-1 &lt; 5.000000e-1)" type="error">suppressed.urdf:7:32: U024 link `other`: inertia principal moments 1.000000e-1, 1.000000e-1, 5.000000e-1 violate the triangle inequality (1.000000e-1 + 1.000000e-1 &lt; 5.000000e-1)</failure>
    </testcase>
    <testcase name="S001 at 10:3" classname="suppressed.urdf">
      <failure message="unknown rule code `U999` (run `capstan rule` for the list)" type="error">suppressed.urdf:10:3: S001 unknown rule code `U999` (run `capstan rule` for the list)</failure>
    </testcase>
  </testsuite>
</testsuites>
