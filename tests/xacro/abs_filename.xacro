<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<link name="x" f="${xacro.abs_filename('inc/data.yaml').endswith('tests/xacro/inc/data.yaml')}"/>
</robot>
