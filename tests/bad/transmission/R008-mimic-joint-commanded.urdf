<?xml version="1.0"?>
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
  <joint name="j2" type="continuous">
    <parent link="b"/><child link="c"/><mimic joint="j1" multiplier="2"/>
  </joint>
  <ros2_control name="rc" type="system">
    <hardware><plugin>mock_components/GenericSystem</plugin></hardware>
    <joint name="j1"><command_interface name="position"/></joint>
    <joint name="j2"><command_interface name="position"/></joint>
  </ros2_control>
</robot>
