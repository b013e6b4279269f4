<?xml version="1.0"?>
<!-- A test robot unlike the humanoid: a crane with a continuous slewing joint, a prismatic
     trolley, a fixed hook lumped into the trolley, a rotated inertial frame and a mesh. -->
<robot name="crane">
  <link name="tower">
    <inertial>
      <origin xyz="0 0 0.5"/>
      <mass value="20"/>
      <inertia ixx="2" ixy="0" ixz="0" iyy="2" iyz="0" izz="0.5"/>
    </inertial>
    <collision><origin xyz="0 0 0.5"/><geometry><box size="0.2 0.2 1"/></geometry></collision>
  </link>
  <joint name="slew" type="continuous">
    <parent link="tower"/><child link="jib"/>
    <origin xyz="0 0 1.05"/>
    <axis xyz="0 0 1"/>
    <limit effort="50" velocity="1"/>
  </joint>
  <link name="jib">
    <!-- principal axes rotated a quarter turn about z: ixx 1 along the link's y axis -->
    <inertial>
      <origin xyz="0.4 0 0" rpy="0 0 1.5707963267948966"/>
      <mass value="4"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="1.05"/>
    </inertial>
    <collision><origin xyz="0.4 0 0"/><geometry><box size="1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="trolley_travel" type="prismatic">
    <parent link="jib"/><child link="trolley"/>
    <origin xyz="0.3 0 -0.1"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.5" effort="100" velocity="0.5"/>
  </joint>
  <link name="trolley">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><mesh filename="meshes/wedge.stl" scale="1 1 1"/></geometry></collision>
  </link>
  <joint name="hook_mount" type="fixed">
    <parent link="trolley"/><child link="hook"/>
    <origin xyz="0 0 -0.2"/>
  </joint>
  <link name="hook">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
</robot>
