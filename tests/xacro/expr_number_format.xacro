<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<link name="x" a="${0.1+0.2}" b="${1/3.0}" c="${2.0}" d="${-0.0}" e="${1e22}" f="${123456789.0*10}" g="${round(2.5)}" h="${float('inf')}"/>
</robot>
