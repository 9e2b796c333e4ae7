<robot name="r">
  <link name="a">
    <visual>
      <geometry><mesh/></geometry>
    </visual>
  </link>
</robot>
