<?xml version="1.0"?>
<robot name="t" xmlns:xacro="http://www.ros.org/wiki/xacro">
<link name="$(env CAPSTAN_XT_VAR)" o="$(optenv CAPSTAN_XT_NOPE fall back words)" p="$(optenv CAPSTAN_XT_VAR x)"/>
</robot>
