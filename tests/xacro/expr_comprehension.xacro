<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<link name="x" v="${[i*i for i in range(4)]}" w="${sum([1,2]) if False else python.sum([1,2,3])}"/>
</robot>
