<robot name="r">
  <link name="a">
    <collision>
      <geometry><box/></geometry>
    </collision>
  </link>
</robot>
