<robot name="r" name="s">
  <link name="a"/>
</robot>
