<?xml version="1.0"?>
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
  <ros2_control name="rc" type="system">
    <hardware><plugin>mock_components/GenericSystem</plugin></hardware>
    <joint name="j1"><command_interface name="position"/></joint>
    <transmission name="t">
      <plugin>transmission_interface/SimpleTransmission</plugin>
      <actuator name="m1" role="actuator1"/>
      <joint name="j1" role="joint1"><mechanical_reduction>0</mechanical_reduction></joint>
    </transmission>
  </ros2_control>
</robot>
