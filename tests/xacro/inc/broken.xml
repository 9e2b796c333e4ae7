<robot><a></robot>
