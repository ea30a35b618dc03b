<robot name="r" xmlns:drake="d" xmlns:geardyn="g">
<link name="a"/>
<joint name="j" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 1" rpy="0 1 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="2" effort="3"/></joint>
<link name="b"><inertial><origin xyz="1 0 0"/><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="f" type="fixed"><parent link="b"/><child link="c"/><origin xyz="0 1 0"/></joint>
<link name="c"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="k" type="prismatic"><parent link="c"/><child link="d"/><axis xyz="1 0 0"/><limit lower="0" upper="1" velocity="1" effort="1"/></joint>
<link name="d"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="w" type="continuous"><parent link="d"/><child link="e"/><axis xyz="0 1 0"/></joint>
<link name="e"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<transmission name="t1"><joint name="j"/><actuator name="m1"><mechanicalReduction>-50</mechanicalReduction><drake:rotor_inertia value="1e-4"/></actuator></transmission>
<transmission name="t2"><joint name="k"/><actuator name="m2"><drake:gear_ratio value="20"/><geardyn:rotor axial_inertia="1e-4" transverse_inertia="1e-4" mass="0.5" xyz="0 0 0" axis="1 0 0"/></actuator></transmission>
<transmission name="t3"><joint name="w"/><actuator name="m3"><mechanicalReduction>3</mechanicalReduction><geardyn:rotor axial_inertia="1e-4" link="c" xyz="0 0 1" axis="0 0 1"/></actuator></transmission>
</robot>
