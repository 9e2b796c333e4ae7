<robot name="r">
  <link nam