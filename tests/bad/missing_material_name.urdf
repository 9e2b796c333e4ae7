<robot name="r">
  <material>
    <color rgba="1 0 0 1"/>
  </material>
  <link name="a"/>
</robot>
