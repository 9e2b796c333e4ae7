<?xml version="1.0"?>
<package format="3"><name>capstan_xt_pkg</name><version>0.0.0</version><description>test</description><maintainer email="a@b.c">a</maintainer><license>MIT</license></package>
