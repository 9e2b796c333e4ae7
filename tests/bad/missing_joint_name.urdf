<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint type="fixed">
    <parent link="a"/>
    <child link="b"/>
  </joint>
</robot>
