<robot name="r">
  <link name="café"/>
</robot>
