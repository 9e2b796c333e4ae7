<robot name="r">
  <link name="a">
    <collision>
      <geometry><cylinder radius="1"/></geometry>
    </collision>
  </link>
</robot>
