<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j">
    <parent link="a"/>
    <child link="b"/>
  </joint>
</robot>
