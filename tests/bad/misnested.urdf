<robot name="r">
  <link name="a">
    <visual>
  </link>
    </visual>
</robot>
