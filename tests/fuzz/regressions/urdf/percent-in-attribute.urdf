<?xml version="1.0"?>
<robot name="chain">
<?xml version="1.0"?>
  <material name="red"><color rgba="1 0 0 1"/></material>
  <link name="base">
<?xml version="1.0"?>
    <visual><geometry><box size="0.2 0.4 0.6"/></geometry><material name="red"/></visual>
    <collision><origin xyz="0 0 0.3"/><geometry><box size="%1$0.4 0.6"/></geometry></collision>
  </link>
  <link name="arm"><collision><geometry><cylinder radius="0.05" length="1.0"/></geometry></collision></link>
    <limit lower="-2" upper="2" velocity="3" effort="10"/>
    <collision><origin xyz="0 0 0.3"/><geometry><box size="0.2 0.4 0.6"/></geometry></collision>
  <link name="tip"><visual><geometry><sphere radius=".."/></geometry></visual></link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="1 0 0" rpy="0  <link nam 0 0"/><axis xyÿ="0 0 1"/>
    <limit lower="-2" upper="2" velocity="3" effort="10"/>
  </joint>
  <joint name="extend" type="prismatic">
    <parent link="arm"/><child link="tip"/><origin xyz="0.5 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="/dev/zero" velocity="1" effort="10"/>
  </joint>
</robot>
