<?xml version="1.0"?>
<!-- The project's own PR2 model, written from the numbers in the PR2 facts sheet
     (pr2_facts.md: joint origins, axes, limits and masses of PR2/pr2_common pr2_description).
     Geometry is boxes and cylinders sized from the upstream collision meshes' bounding boxes;
     visuals equal collisions. Departures from upstream, on purpose:
     - the gripper fingers are two prismatic joints (0 to 0.045 m each, opening 0 to 0.09 m)
       with box fingers, instead of revolute fingers driven through r_gripper_joint;
     - the tilting Hokuyo's box stops 0.01 m above the mount joint, so that the laser origin
       (laser_tilt_link, 0.03 m above the joint) lies outside every robot body;
     - no forearm/wrist/camera meshes, no Kinect, no sensor plugins or transmissions. -->
<robot name="pr2">
  <material name="grey"><color rgba="0.55 0.56 0.58 1"/></material>
  <material name="dark"><color rgba="0.18 0.18 0.2 1"/></material>
  <material name="white"><color rgba="0.9 0.9 0.9 1"/></material>
  <material name="blue"><color rgba="0.25 0.35 0.65 1"/></material>
  <material name="black"><color rgba="0.05 0.05 0.05 1"/></material>
  <link name="base_footprint">
  </link>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.051" rpy="0 0 0"/>
  </joint>
  <link name="base_link">
    <inertial><mass value="116"/><origin xyz="-0.061 0 0.1465" rpy="0 0 0"/><inertia ixx="1.16" ixy="0" ixz="0" iyy="1.16" iyz="0" izz="1.16"/></inertial>
    <visual><origin xyz="0 0 0.115" rpy="0 0 0"/><geometry><box size="0.668 0.668 0.23"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.115" rpy="0 0 0"/><geometry><box size="0.668 0.668 0.23"/></geometry></collision>
    <visual><origin xyz="-0.2945 0 0.443" rpy="0 0 0"/><geometry><box size="0.079 0.42 0.426"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="-0.2945 0 0.443" rpy="0 0 0"/><geometry><box size="0.079 0.42 0.426"/></geometry></collision>
    <visual><origin xyz="0.25 0 0.2625" rpy="0 0 0"/><geometry><box size="0.1 0.092 0.065"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0.25 0 0.2625" rpy="0 0 0"/><geometry><box size="0.1 0.092 0.065"/></geometry></collision>
  </link>
  <joint name="base_bellow_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_bellow_link"/>
    <origin xyz="-0.29 0 0.8" rpy="0 0 0"/>
  </joint>
  <link name="base_bellow_link">
    <inertial><mass value="1"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.05 0.37 0.3"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.05 0.37 0.3"/></geometry></collision>
  </link>
  <joint name="base_laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_laser_link"/>
    <origin xyz="0.275 0 0.252" rpy="0 0 0"/>
  </joint>
  <link name="base_laser_link">
    <inertial><mass value="0.001"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/></inertial>
  </link>
  <joint name="fl_caster_rotation_joint" type="continuous">
    <parent link="base_link"/>
    <child link="fl_caster_rotation_link"/>
    <origin xyz="0.2246 0.2246 0.0282" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit velocity="10" effort="6.5"/>
  </joint>
  <link name="fl_caster_rotation_link">
    <inertial><mass value="3.473"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.03473" ixy="0" ixz="0" iyy="0.03473" iyz="0" izz="0.03473"/></inertial>
    <visual><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><box size="0.06 0.12 0.03"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><box size="0.06 0.12 0.03"/></geometry></collision>
  </link>
  <joint name="fl_caster_l_wheel_joint" type="continuous">
    <parent link="fl_caster_rotation_link"/>
    <child link="fl_caster_l_wheel_link"/>
    <origin xyz="0 0.049 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit velocity="15" effort="7"/>
  </joint>
  <link name="fl_caster_l_wheel_link">
    <inertial><mass value="0.44036"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.004404" ixy="0" ixz="0" iyy="0.004404" iyz="0" izz="0.004404"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.074792" length="0.034"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.074792" length="0.034"/></geometry></collision>
  </link>
  <joint name="fl_caster_r_wheel_joint" type="continuous">
    <parent link="fl_caster_rotation_link"/>
    <child link="fl_caster_r_wheel_link"/>
    <origin xyz="0 -0.049 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit velocity="15" effort="7"/>
  </joint>
  <link name="fl_caster_r_wheel_link">
    <inertial><mass value="0.44036"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.004404" ixy="0" ixz="0" iyy="0.004404" iyz="0" izz="0.004404"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.074792" length="0.034"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.074792" length="0.034"/></geometry></collision>
  </link>
  <joint name="fr_caster_rotation_joint" type="continuous">
    <parent link="base_link"/>
    <child link="fr_caster_rotation_link"/>
    <origin xyz="0.2246 -0.2246 0.0282" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit velocity="10" effort="6.5"/>
  </joint>
  <link name="fr_caster_rotation_link">
    <inertial><mass value="3.473"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.03473" ixy="0" ixz="0" iyy="0.03473" iyz="0" izz="0.03473"/></inertial>
    <visual><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><box size="0.06 0.12 0.03"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><box size="0.06 0.12 0.03"/></geometry></collision>
  </link>
  <joint name="fr_caster_l_wheel_joint" type="continuous">
    <parent link="fr_caster_rotation_link"/>
    <child link="fr_caster_l_wheel_link"/>
    <origin xyz="0 0.049 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit velocity="15" effort="7"/>
  </joint>
  <link name="fr_caster_l_wheel_link">
    <inertial><mass value="0.44036"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.004404" ixy="0" ixz="0" iyy="0.004404" iyz="0" izz="0.004404"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.074792" length="0.034"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.074792" length="0.034"/></geometry></collision>
  </link>
  <joint name="fr_caster_r_wheel_joint" type="continuous">
    <parent link="fr_caster_rotation_link"/>
    <child link="fr_caster_r_wheel_link"/>
    <origin xyz="0 -0.049 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit velocity="15" effort="7"/>
  </joint>
  <link name="fr_caster_r_wheel_link">
    <inertial><mass value="0.44036"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.004404" ixy="0" ixz="0" iyy="0.004404" iyz="0" izz="0.004404"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.074792" length="0.034"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.074792" length="0.034"/></geometry></collision>
  </link>
  <joint name="bl_caster_rotation_joint" type="continuous">
    <parent link="base_link"/>
    <child link="bl_caster_rotation_link"/>
    <origin xyz="-0.2246 0.2246 0.0282" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit velocity="10" effort="6.5"/>
  </joint>
  <link name="bl_caster_rotation_link">
    <inertial><mass value="3.473"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.03473" ixy="0" ixz="0" iyy="0.03473" iyz="0" izz="0.03473"/></inertial>
    <visual><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><box size="0.06 0.12 0.03"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><box size="0.06 0.12 0.03"/></geometry></collision>
  </link>
  <joint name="bl_caster_l_wheel_joint" type="continuous">
    <parent link="bl_caster_rotation_link"/>
    <child link="bl_caster_l_wheel_link"/>
    <origin xyz="0 0.049 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit velocity="15" effort="7"/>
  </joint>
  <link name="bl_caster_l_wheel_link">
    <inertial><mass value="0.44036"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.004404" ixy="0" ixz="0" iyy="0.004404" iyz="0" izz="0.004404"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.074792" length="0.034"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.074792" length="0.034"/></geometry></collision>
  </link>
  <joint name="bl_caster_r_wheel_joint" type="continuous">
    <parent link="bl_caster_rotation_link"/>
    <child link="bl_caster_r_wheel_link"/>
    <origin xyz="0 -0.049 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit velocity="15" effort="7"/>
  </joint>
  <link name="bl_caster_r_wheel_link">
    <inertial><mass value="0.44036"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.004404" ixy="0" ixz="0" iyy="0.004404" iyz="0" izz="0.004404"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.074792" length="0.034"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.074792" length="0.034"/></geometry></collision>
  </link>
  <joint name="br_caster_rotation_joint" type="continuous">
    <parent link="base_link"/>
    <child link="br_caster_rotation_link"/>
    <origin xyz="-0.2246 -0.2246 0.0282" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit velocity="10" effort="6.5"/>
  </joint>
  <link name="br_caster_rotation_link">
    <inertial><mass value="3.473"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.03473" ixy="0" ixz="0" iyy="0.03473" iyz="0" izz="0.03473"/></inertial>
    <visual><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><box size="0.06 0.12 0.03"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><box size="0.06 0.12 0.03"/></geometry></collision>
  </link>
  <joint name="br_caster_l_wheel_joint" type="continuous">
    <parent link="br_caster_rotation_link"/>
    <child link="br_caster_l_wheel_link"/>
    <origin xyz="0 0.049 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit velocity="15" effort="7"/>
  </joint>
  <link name="br_caster_l_wheel_link">
    <inertial><mass value="0.44036"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.004404" ixy="0" ixz="0" iyy="0.004404" iyz="0" izz="0.004404"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.074792" length="0.034"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.074792" length="0.034"/></geometry></collision>
  </link>
  <joint name="br_caster_r_wheel_joint" type="continuous">
    <parent link="br_caster_rotation_link"/>
    <child link="br_caster_r_wheel_link"/>
    <origin xyz="0 -0.049 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit velocity="15" effort="7"/>
  </joint>
  <link name="br_caster_r_wheel_link">
    <inertial><mass value="0.44036"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.004404" ixy="0" ixz="0" iyy="0.004404" iyz="0" izz="0.004404"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.074792" length="0.034"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.074792" length="0.034"/></geometry></collision>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="torso_lift_link"/>
    <origin xyz="-0.05 0 0.739675" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.33" velocity="0.013" effort="10000"/>
  </joint>
  <link name="torso_lift_link">
    <inertial><mass value="36.248"/><origin xyz="-0.1 0 -0.0885" rpy="0 0 0"/><inertia ixx="0.36248" ixy="0" ixz="0" iyy="0.36248" iyz="0" izz="0.36248"/></inertial>
    <visual><origin xyz="-0.088 0 -0.096" rpy="0 0 0"/><geometry><box size="0.4 0.528 0.82"/></geometry><material name="white"/></visual>
    <collision><origin xyz="-0.088 0 -0.096" rpy="0 0 0"/><geometry><box size="0.4 0.528 0.82"/></geometry></collision>
  </link>
  <joint name="imu_joint" type="fixed">
    <parent link="torso_lift_link"/>
    <child link="imu_link"/>
    <origin xyz="-0.02977 -0.1497 0.164" rpy="0 3.141593 0"/>
  </joint>
  <link name="imu_link">
    <inertial><mass value="0.001"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/></inertial>
  </link>
  <joint name="head_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="head_pan_link"/>
    <origin xyz="-0.01707 0 0.38145" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.007" upper="3.007" velocity="6" effort="2.645"/>
  </joint>
  <link name="head_pan_link">
    <inertial><mass value="6.339"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.06339" ixy="0" ixz="0" iyy="0.06339" iyz="0" izz="0.06339"/></inertial>
    <visual><origin xyz="0.016 0.0005 0.0065" rpy="0 0 0"/><geometry><box size="0.258 0.321 0.145"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0.016 0.0005 0.0065" rpy="0 0 0"/><geometry><box size="0.258 0.321 0.145"/></geometry></collision>
  </link>
  <joint name="head_tilt_joint" type="revolute">
    <parent link="head_pan_link"/>
    <child link="head_tilt_link"/>
    <origin xyz="0.068 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.471238" upper="1.39626" velocity="5" effort="18"/>
  </joint>
  <link name="head_tilt_link">
    <inertial><mass value="4.479"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.04479" ixy="0" ixz="0" iyy="0.04479" iyz="0" izz="0.04479"/></inertial>
    <visual><origin xyz="-0.051 0 0.1005" rpy="0 0 0"/><geometry><box size="0.264 0.294 0.109"/></geometry><material name="white"/></visual>
    <collision><origin xyz="-0.051 0 0.1005" rpy="0 0 0"/><geometry><box size="0.264 0.294 0.109"/></geometry></collision>
  </link>
  <joint name="head_plate_frame_joint" type="fixed">
    <parent link="head_tilt_link"/>
    <child link="head_plate_frame"/>
    <origin xyz="0.0232 0 0.0645" rpy="0 0 0"/>
  </joint>
  <link name="head_plate_frame">
    <inertial><mass value="0.01"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
  </link>
  <joint name="wide_stereo_frame_joint" type="fixed">
    <parent link="head_plate_frame"/>
    <child link="wide_stereo_link"/>
    <origin xyz="0.045 0.03 0.0501" rpy="0 0 0"/>
  </joint>
  <link name="wide_stereo_link">
    <inertial><mass value="0.001"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/></inertial>
  </link>
  <joint name="narrow_stereo_frame_joint" type="fixed">
    <parent link="head_plate_frame"/>
    <child link="narrow_stereo_link"/>
    <origin xyz="0.045 0.06 0.0501" rpy="0 0 0"/>
  </joint>
  <link name="narrow_stereo_link">
    <inertial><mass value="0.001"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/></inertial>
  </link>
  <joint name="high_def_frame_joint" type="fixed">
    <parent link="head_plate_frame"/>
    <child link="high_def_frame"/>
    <origin xyz="0.046457 -0.11 0.0546" rpy="0 0 0"/>
  </joint>
  <link name="high_def_frame">
    <inertial><mass value="0.001"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/></inertial>
  </link>
  <joint name="projector_wg6802418_frame_joint" type="fixed">
    <parent link="head_plate_frame"/>
    <child link="projector_wg6802418_frame"/>
    <origin xyz="0 0.11 0.0546" rpy="0 0 0"/>
  </joint>
  <link name="projector_wg6802418_frame">
    <inertial><mass value="0.001"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/></inertial>
  </link>
  <joint name="laser_tilt_mount_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="laser_tilt_mount_link"/>
    <origin xyz="0.09893 0 0.227" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.7854" upper="1.48353" velocity="10" effort="0.65"/>
  </joint>
  <link name="laser_tilt_mount_link">
    <inertial><mass value="0.591"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.00591" ixy="0" ixz="0" iyy="0.00591" iyz="0" izz="0.00591"/></inertial>
    <visual><origin xyz="-0.003 0 -0.024" rpy="0 0 0"/><geometry><box size="0.122 0.162 0.068"/></geometry><material name="black"/></visual>
    <collision><origin xyz="-0.003 0 -0.024" rpy="0 0 0"/><geometry><box size="0.122 0.162 0.068"/></geometry></collision>
  </link>
  <joint name="laser_tilt_joint" type="fixed">
    <parent link="laser_tilt_mount_link"/>
    <child link="laser_tilt_link"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
  </joint>
  <link name="laser_tilt_link">
    <inertial><mass value="0.001"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/></inertial>
  </link>
  <joint name="r_shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="r_shoulder_pan_link"/>
    <origin xyz="0 -0.188 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.2854" upper="0.7146" velocity="2.088" effort="30"/>
  </joint>
  <link name="r_shoulder_pan_link">
    <inertial><mass value="25.8"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.258" ixy="0" ixz="0" iyy="0.258" iyz="0" izz="0.258"/></inertial>
    <visual><origin xyz="0 0 -0.1745" rpy="0 0 0"/><geometry><cylinder radius="0.127" length="0.633"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 -0.1745" rpy="0 0 0"/><geometry><cylinder radius="0.127" length="0.633"/></geometry></collision>
    <visual><origin xyz="0.1145 0 0" rpy="0 0 0"/><geometry><box size="0.229 0.14 0.14"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0.1145 0 0" rpy="0 0 0"/><geometry><box size="0.229 0.14 0.14"/></geometry></collision>
  </link>
  <joint name="r_shoulder_lift_joint" type="revolute">
    <parent link="r_shoulder_pan_link"/>
    <child link="r_shoulder_lift_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="1.3963" velocity="2.082" effort="30"/>
  </joint>
  <link name="r_shoulder_lift_link">
    <inertial><mass value="2.75"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.0275" ixy="0" ixz="0" iyy="0.0275" iyz="0" izz="0.0275"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.08" length="0.16"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.08" length="0.16"/></geometry></collision>
  </link>
  <joint name="r_upper_arm_roll_joint" type="revolute">
    <parent link="r_shoulder_lift_link"/>
    <child link="r_upper_arm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.9" upper="0.8" velocity="3.27" effort="30"/>
  </joint>
  <link name="r_upper_arm_roll_link">
    <inertial><mass value="0.1"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="r_upper_arm_joint" type="fixed">
    <parent link="r_upper_arm_roll_link"/>
    <child link="r_upper_arm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_upper_arm_link">
    <inertial><mass value="6.018"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.06018" ixy="0" ixz="0" iyy="0.06018" iyz="0" izz="0.06018"/></inertial>
    <visual><origin xyz="0.282 0 -0.0015" rpy="0 0 0"/><geometry><box size="0.404 0.154 0.169"/></geometry><material name="blue"/></visual>
    <collision><origin xyz="0.282 0 -0.0015" rpy="0 0 0"/><geometry><box size="0.404 0.154 0.169"/></geometry></collision>
  </link>
  <joint name="r_elbow_flex_joint" type="revolute">
    <parent link="r_upper_arm_link"/>
    <child link="r_elbow_flex_link"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3213" upper="0" velocity="3.3" effort="30"/>
  </joint>
  <link name="r_elbow_flex_link">
    <inertial><mass value="1.903"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.01903" ixy="0" ixz="0" iyy="0.01903" iyz="0" izz="0.01903"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.06" length="0.12"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.06" length="0.12"/></geometry></collision>
  </link>
  <joint name="r_forearm_roll_joint" type="continuous">
    <parent link="r_elbow_flex_link"/>
    <child link="r_forearm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit velocity="3.6" effort="30"/>
  </joint>
  <link name="r_forearm_roll_link">
    <inertial><mass value="0.1"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="r_forearm_joint" type="fixed">
    <parent link="r_forearm_roll_link"/>
    <child link="r_forearm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_forearm_link">
    <inertial><mass value="2.58"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.0258" ixy="0" ixz="0" iyy="0.0258" iyz="0" izz="0.0258"/></inertial>
    <visual><origin xyz="0.2085 0 0.006" rpy="0 0 0"/><geometry><box size="0.297 0.12 0.12"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0.2085 0 0.006" rpy="0 0 0"/><geometry><box size="0.297 0.12 0.12"/></geometry></collision>
  </link>
  <joint name="r_wrist_flex_joint" type="revolute">
    <parent link="r_forearm_link"/>
    <child link="r_wrist_flex_link"/>
    <origin xyz="0.321 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.18" upper="0" velocity="3.078" effort="10"/>
  </joint>
  <link name="r_wrist_flex_link">
    <inertial><mass value="0.614"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.00614" ixy="0" ixz="0" iyy="0.00614" iyz="0" izz="0.00614"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.035" length="0.08"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.035" length="0.08"/></geometry></collision>
  </link>
  <joint name="r_wrist_roll_joint" type="continuous">
    <parent link="r_wrist_flex_link"/>
    <child link="r_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit velocity="3.6" effort="10"/>
  </joint>
  <link name="r_wrist_roll_link">
    <inertial><mass value="0.1"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="r_gripper_palm_joint" type="fixed">
    <parent link="r_wrist_roll_link"/>
    <child link="r_gripper_palm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_gripper_palm_link">
    <inertial><mass value="0.58"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.0058" ixy="0" ixz="0" iyy="0.0058" iyz="0" izz="0.0058"/></inertial>
    <visual><origin xyz="0.077 0 0" rpy="0 0 0"/><geometry><box size="0.096 0.1 0.048"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0.077 0 0" rpy="0 0 0"/><geometry><box size="0.096 0.1 0.048"/></geometry></collision>
  </link>
  <joint name="r_gripper_l_finger_joint" type="prismatic">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_l_finger_link"/>
    <origin xyz="0.125 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.045" velocity="0.1" effort="1000"/>
  </joint>
  <link name="r_gripper_l_finger_link">
    <inertial><mass value="0.215"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.00215" ixy="0" ixz="0" iyy="0.00215" iyz="0" izz="0.00215"/></inertial>
    <visual><origin xyz="0.0375 0.005 0" rpy="0 0 0"/><geometry><box size="0.075 0.01 0.022"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0.0375 0.005 0" rpy="0 0 0"/><geometry><box size="0.075 0.01 0.022"/></geometry></collision>
  </link>
  <joint name="r_gripper_r_finger_joint" type="prismatic">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_r_finger_link"/>
    <origin xyz="0.125 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.045" velocity="0.1" effort="1000"/>
  </joint>
  <link name="r_gripper_r_finger_link">
    <inertial><mass value="0.215"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.00215" ixy="0" ixz="0" iyy="0.00215" iyz="0" izz="0.00215"/></inertial>
    <visual><origin xyz="0.0375 -0.005 0" rpy="0 0 0"/><geometry><box size="0.075 0.01 0.022"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0.0375 -0.005 0" rpy="0 0 0"/><geometry><box size="0.075 0.01 0.022"/></geometry></collision>
  </link>
  <joint name="r_gripper_tool_joint" type="fixed">
    <parent link="r_gripper_palm_link"/>
    <child link="r_gripper_tool_frame"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_gripper_tool_frame">
  </link>
  <joint name="l_shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="l_shoulder_pan_link"/>
    <origin xyz="0 0.188 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7146" upper="2.2854" velocity="2.088" effort="30"/>
  </joint>
  <link name="l_shoulder_pan_link">
    <inertial><mass value="25.8"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.258" ixy="0" ixz="0" iyy="0.258" iyz="0" izz="0.258"/></inertial>
    <visual><origin xyz="0 0 -0.1745" rpy="0 0 0"/><geometry><cylinder radius="0.127" length="0.633"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 -0.1745" rpy="0 0 0"/><geometry><cylinder radius="0.127" length="0.633"/></geometry></collision>
    <visual><origin xyz="0.1145 0 0" rpy="0 0 0"/><geometry><box size="0.229 0.14 0.14"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0.1145 0 0" rpy="0 0 0"/><geometry><box size="0.229 0.14 0.14"/></geometry></collision>
  </link>
  <joint name="l_shoulder_lift_joint" type="revolute">
    <parent link="l_shoulder_pan_link"/>
    <child link="l_shoulder_lift_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="1.3963" velocity="2.082" effort="30"/>
  </joint>
  <link name="l_shoulder_lift_link">
    <inertial><mass value="2.75"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.0275" ixy="0" ixz="0" iyy="0.0275" iyz="0" izz="0.0275"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.08" length="0.16"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.08" length="0.16"/></geometry></collision>
  </link>
  <joint name="l_upper_arm_roll_joint" type="revolute">
    <parent link="l_shoulder_lift_link"/>
    <child link="l_upper_arm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="3.9" velocity="3.27" effort="30"/>
  </joint>
  <link name="l_upper_arm_roll_link">
    <inertial><mass value="0.1"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="l_upper_arm_joint" type="fixed">
    <parent link="l_upper_arm_roll_link"/>
    <child link="l_upper_arm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_upper_arm_link">
    <inertial><mass value="6.018"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.06018" ixy="0" ixz="0" iyy="0.06018" iyz="0" izz="0.06018"/></inertial>
    <visual><origin xyz="0.282 0 -0.0015" rpy="0 0 0"/><geometry><box size="0.404 0.154 0.169"/></geometry><material name="blue"/></visual>
    <collision><origin xyz="0.282 0 -0.0015" rpy="0 0 0"/><geometry><box size="0.404 0.154 0.169"/></geometry></collision>
  </link>
  <joint name="l_elbow_flex_joint" type="revolute">
    <parent link="l_upper_arm_link"/>
    <child link="l_elbow_flex_link"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3213" upper="0" velocity="3.3" effort="30"/>
  </joint>
  <link name="l_elbow_flex_link">
    <inertial><mass value="1.903"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.01903" ixy="0" ixz="0" iyy="0.01903" iyz="0" izz="0.01903"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.06" length="0.12"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.06" length="0.12"/></geometry></collision>
  </link>
  <joint name="l_forearm_roll_joint" type="continuous">
    <parent link="l_elbow_flex_link"/>
    <child link="l_forearm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit velocity="3.6" effort="30"/>
  </joint>
  <link name="l_forearm_roll_link">
    <inertial><mass value="0.1"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="l_forearm_joint" type="fixed">
    <parent link="l_forearm_roll_link"/>
    <child link="l_forearm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_forearm_link">
    <inertial><mass value="2.58"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.0258" ixy="0" ixz="0" iyy="0.0258" iyz="0" izz="0.0258"/></inertial>
    <visual><origin xyz="0.2085 0 0.006" rpy="0 0 0"/><geometry><box size="0.297 0.12 0.12"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0.2085 0 0.006" rpy="0 0 0"/><geometry><box size="0.297 0.12 0.12"/></geometry></collision>
  </link>
  <joint name="l_wrist_flex_joint" type="revolute">
    <parent link="l_forearm_link"/>
    <child link="l_wrist_flex_link"/>
    <origin xyz="0.321 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.18" upper="0" velocity="3.078" effort="10"/>
  </joint>
  <link name="l_wrist_flex_link">
    <inertial><mass value="0.614"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.00614" ixy="0" ixz="0" iyy="0.00614" iyz="0" izz="0.00614"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.035" length="0.08"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.035" length="0.08"/></geometry></collision>
  </link>
  <joint name="l_wrist_roll_joint" type="continuous">
    <parent link="l_wrist_flex_link"/>
    <child link="l_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit velocity="3.6" effort="10"/>
  </joint>
  <link name="l_wrist_roll_link">
    <inertial><mass value="0.1"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="l_gripper_palm_joint" type="fixed">
    <parent link="l_wrist_roll_link"/>
    <child link="l_gripper_palm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_gripper_palm_link">
    <inertial><mass value="0.58"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.0058" ixy="0" ixz="0" iyy="0.0058" iyz="0" izz="0.0058"/></inertial>
    <visual><origin xyz="0.077 0 0" rpy="0 0 0"/><geometry><box size="0.096 0.1 0.048"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0.077 0 0" rpy="0 0 0"/><geometry><box size="0.096 0.1 0.048"/></geometry></collision>
  </link>
  <joint name="l_gripper_l_finger_joint" type="prismatic">
    <parent link="l_gripper_palm_link"/>
    <child link="l_gripper_l_finger_link"/>
    <origin xyz="0.125 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.045" velocity="0.1" effort="1000"/>
  </joint>
  <link name="l_gripper_l_finger_link">
    <inertial><mass value="0.215"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.00215" ixy="0" ixz="0" iyy="0.00215" iyz="0" izz="0.00215"/></inertial>
    <visual><origin xyz="0.0375 0.005 0" rpy="0 0 0"/><geometry><box size="0.075 0.01 0.022"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0.0375 0.005 0" rpy="0 0 0"/><geometry><box size="0.075 0.01 0.022"/></geometry></collision>
  </link>
  <joint name="l_gripper_r_finger_joint" type="prismatic">
    <parent link="l_gripper_palm_link"/>
    <child link="l_gripper_r_finger_link"/>
    <origin xyz="0.125 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.045" velocity="0.1" effort="1000"/>
  </joint>
  <link name="l_gripper_r_finger_link">
    <inertial><mass value="0.215"/><origin xyz="0 0 0" rpy="0 0 0"/><inertia ixx="0.00215" ixy="0" ixz="0" iyy="0.00215" iyz="0" izz="0.00215"/></inertial>
    <visual><origin xyz="0.0375 -0.005 0" rpy="0 0 0"/><geometry><box size="0.075 0.01 0.022"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0.0375 -0.005 0" rpy="0 0 0"/><geometry><box size="0.075 0.01 0.022"/></geometry></collision>
  </link>
  <joint name="l_gripper_tool_joint" type="fixed">
    <parent link="l_gripper_palm_link"/>
    <child link="l_gripper_tool_frame"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_gripper_tool_frame">
  </link>
</robot>
