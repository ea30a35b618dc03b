<robot name="r">
<link name="base"/>
<link name="a"/>
<joint name="j" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
<joint name="self" type="continuous"><parent link="b"/><child link="b"/></joint>
<link name="b"/>
</robot>
