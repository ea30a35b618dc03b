<robot name="r">
<link name="base"/>
<joint name="sl&ide" type="continuous"><parent link="base"/><child link="a"/></joint>
<link name="a"/>
<joint name="knee" type="continuous"><parent link="base"/><child link="b"/></joint>
<link name="b"/>
</robot>
