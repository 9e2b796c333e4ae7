<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<link name="a&amp;b" q="&quot;x&quot;" t="&lt;&gt;">a &lt; b &amp; c &gt; d "q"</link>
</robot>
