<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="fixed">
    <origin xyz="0 inf 0"/>
    <parent link="a"/>
    <child link="b"/>
  </joint>
</robot>
