<?xml version="1.0"?>
<robot name="mecanum_platform">
  <material name="chassis_orange"><color rgba="0.93 0.45 0.10 1"/></material>
  <material name="hub_grey"><color rgba="0.35 0.35 0.38 1"/></material>
  <material name="roller_black"><color rgba="0.08 0.08 0.08 1"/></material>
  <material name="lidar_blue"><color rgba="0.15 0.35 0.85 1"/></material>
  <link name="base_link">
    <inertial><origin xyz="0 0 0.13" rpy="0 0 0"/><mass value="16.0"/><inertia ixx="0.232533" ixy="0" ixz="0" iyy="0.352533" iyz="0" izz="0.546667"/></inertial>
    <visual><origin xyz="0 0 0.13" rpy="0 0 0"/><geometry><box size="0.5 0.4 0.12"/></geometry><material name="chassis_orange"/></visual>
    <visual><origin xyz="0.16999999999999998 0 0.22" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.06"/></geometry><material name="lidar_blue"/></visual>
    <collision><origin xyz="0 0 0.13" rpy="0 0 0"/><geometry><box size="0.5 0.4 0.12"/></geometry></collision>
  </link>
  <link name="wheel_fl">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1.0"/><inertia ixx="0.00165233" ixy="0" ixz="0" iyy="0.002888" iyz="0" izz="0.00165233"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.0520" length="0.05"/></geometry><material name="hub_grey"/></visual>
    <visual><origin xyz="0.06400 0.00000 0.00000" rpy="-0.00000 -0.78540 -1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="0.04525 0.00000 0.04525" rpy="0.52360 -0.95532 -1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="0.00000 0.00000 0.06400" rpy="-0.78540 -1.57080 0.00000"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="-0.04525 0.00000 0.04525" rpy="-2.61799 -0.95532 1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="-0.06400 0.00000 0.00000" rpy="-3.14159 -0.78540 1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="-0.04525 0.00000 -0.04525" rpy="2.61799 -0.95532 1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="-0.00000 0.00000 -0.06400" rpy="-2.35619 -1.57080 0.00000"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="0.04525 0.00000 -0.04525" rpy="-0.52360 -0.95532 -1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
  </link>
  <joint name="wheel_fl_joint" type="continuous"><parent link="base_link"/><child link="wheel_fl"/><origin xyz="0.2 0.23 0.076" rpy="0 0 0"/><axis xyz="0 1 0"/><limit effort="12" velocity="40"/><dynamics damping="0.01" friction="0"/></joint>
  <link name="wheel_fr">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1.0"/><inertia ixx="0.00165233" ixy="0" ixz="0" iyy="0.002888" iyz="0" izz="0.00165233"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.0520" length="0.05"/></geometry><material name="hub_grey"/></visual>
    <visual><origin xyz="0.06400 0.00000 0.00000" rpy="0.00000 0.78540 -1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="0.04525 0.00000 0.04525" rpy="0.52360 0.95532 -1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="0.00000 0.00000 0.06400" rpy="2.35619 1.57080 0.00000"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="-0.04525 0.00000 0.04525" rpy="-2.61799 0.95532 1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="-0.06400 0.00000 0.00000" rpy="-3.14159 0.78540 1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="-0.04525 0.00000 -0.04525" rpy="2.61799 0.95532 1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="-0.00000 0.00000 -0.06400" rpy="0.78540 1.57080 0.00000"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="0.04525 0.00000 -0.04525" rpy="-0.52360 0.95532 -1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
  </link>
  <joint name="wheel_fr_joint" type="continuous"><parent link="base_link"/><child link="wheel_fr"/><origin xyz="0.2 -0.23 0.076" rpy="0 0 0"/><axis xyz="0 1 0"/><limit effort="12" velocity="40"/><dynamics damping="0.01" friction="0"/></joint>
  <link name="wheel_rl">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1.0"/><inertia ixx="0.00165233" ixy="0" ixz="0" iyy="0.002888" iyz="0" izz="0.00165233"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.0520" length="0.05"/></geometry><material name="hub_grey"/></visual>
    <visual><origin xyz="0.06400 0.00000 0.00000" rpy="0.00000 0.78540 -1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="0.04525 0.00000 0.04525" rpy="0.52360 0.95532 -1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="0.00000 0.00000 0.06400" rpy="2.35619 1.57080 0.00000"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="-0.04525 0.00000 0.04525" rpy="-2.61799 0.95532 1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="-0.06400 0.00000 0.00000" rpy="-3.14159 0.78540 1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="-0.04525 0.00000 -0.04525" rpy="2.61799 0.95532 1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="-0.00000 0.00000 -0.06400" rpy="0.78540 1.57080 0.00000"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="0.04525 0.00000 -0.04525" rpy="-0.52360 0.95532 -1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
  </link>
  <joint name="wheel_rl_joint" type="continuous"><parent link="base_link"/><child link="wheel_rl"/><origin xyz="-0.2 0.23 0.076" rpy="0 0 0"/><axis xyz="0 1 0"/><limit effort="12" velocity="40"/><dynamics damping="0.01" friction="0"/></joint>
  <link name="wheel_rr">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1.0"/><inertia ixx="0.00165233" ixy="0" ixz="0" iyy="0.002888" iyz="0" izz="0.00165233"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.0520" length="0.05"/></geometry><material name="hub_grey"/></visual>
    <visual><origin xyz="0.06400 0.00000 0.00000" rpy="-0.00000 -0.78540 -1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="0.04525 0.00000 0.04525" rpy="0.52360 -0.95532 -1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="0.00000 0.00000 0.06400" rpy="-0.78540 -1.57080 0.00000"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="-0.04525 0.00000 0.04525" rpy="-2.61799 -0.95532 1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="-0.06400 0.00000 0.00000" rpy="-3.14159 -0.78540 1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="-0.04525 0.00000 -0.04525" rpy="2.61799 -0.95532 1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="-0.00000 0.00000 -0.06400" rpy="-2.35619 -1.57080 0.00000"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
    <visual><origin xyz="0.04525 0.00000 -0.04525" rpy="-0.52360 -0.95532 -1.57080"/><geometry><cylinder radius="0.012" length="0.045"/></geometry><material name="roller_black"/></visual>
  </link>
  <joint name="wheel_rr_joint" type="continuous"><parent link="base_link"/><child link="wheel_rr"/><origin xyz="-0.2 -0.23 0.076" rpy="0 0 0"/><axis xyz="0 1 0"/><limit effort="12" velocity="40"/><dynamics damping="0.01" friction="0"/></joint>
</robot>
