<?xml version="1.0"?>
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
  <ros2_control name="rc" type="system">
    <hardware><plugin>mock_components/GenericSystem</plugin></hardware>
    <transmission name="t">
      <plugin>transmission_interface/SimpleTransmission</plugin>
      <actuator name="m1" role="actuator1"/>
      <joint name="j1" role="joint1"/>
    </transmission>
  </ros2_control>
</robot>
