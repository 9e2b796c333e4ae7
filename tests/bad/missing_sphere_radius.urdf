<robot name="r">
  <link name="a">
    <collision>
      <geometry><sphere/></geometry>
    </collision>
  </link>
</robot>
