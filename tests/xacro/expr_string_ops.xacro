<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<link name="x" a="${'abc'.upper()}" b="${'%s-%d' % ('a', 3)}" c="${'{}-{}'.format(1,2)}" d="${','.join(['a','b'])}"/>
</robot>
