<robot name="r">
  <material name="m"><color rgba="1 0 0 1"/></material>
  <material name="m"><color rgba="0 1 0 1"/></material>
  <link name="a"/>
</robot>
