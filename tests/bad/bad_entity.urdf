<robot name="r&nope;">
  <link name="a"/>
</robot>
