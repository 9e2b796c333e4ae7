<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<link name="x" a="${pi}" b="${sin(pi/2)}" c="${math.sqrt(2)}" d="${radians(180)}" e="${2**10}" f="${7//2} ${-7//2} ${7%3}"/>
</robot>
