<?xml version="1.0"?>
<robot name="r" xmlns:capstan="urn:capstan:tendon:1">
  <link name="a"/>
  <link name="b"/>
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
  <capstan:drive joint="j1" name="m1"/>
  <transmission name="t">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="j1"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
</robot>
