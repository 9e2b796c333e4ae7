<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<link name="x" v="${xacro.tokenize('a, b;c')}" w="${xacro.tokenize('a b', sep=' ')}"/>
</robot>
