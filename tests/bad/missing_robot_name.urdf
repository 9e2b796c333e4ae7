<robot>
  <link name="a"/>
</robot>
