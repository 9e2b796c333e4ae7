<robot name="r"><link name="a"/></robot>
<robot name="s"/>
