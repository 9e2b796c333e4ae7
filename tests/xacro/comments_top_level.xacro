<?xml version="1.0"?>
<!-- top comment -->
<?pi some data?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<link name="x"/>
</robot>
<!-- trailing -->
