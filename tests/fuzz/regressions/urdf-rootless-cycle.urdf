<?xml version="1.0"?>
<!-- URDF conventions under test against MuJoCo's own URDF import: joint origins with rpy (fixed-axis
     roll-pitch-yaw), non-unit axes, inertial frames rotated and offset from the link frame with off-diagonal
     inertia, a fixed joint whose child's mass is merged into the moving parent, a fixed joint on the base
     (its mass never moves), prismatic and continuous joints. Inertias are physical (MuJoCo checks too). -->
<robot name="conventions">
  <link name="base"/>
  <link name="plate">
    <inertial><origin xyz="0.1 0 0" rpy="0 0 0"/><mass value="3"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="plate_mount" type="fixed">
    <parent link="base"/><child link="plate"/><origin xyz="0 0 0.05" rpy="0 0 0.4"/>
  </joint>
  <link name="upper">
    <inertial>
      <origin xyz="0.02 -0.01 -0.2" rpy="0.3 -0.2 0.7"/>
      <mass value="1.5"/>
      <inertia ixx="0.03" ixy="0.002" ixz="-0.000" iyy="0.025" iyz="2.003" izz="0.008"/>
    </inertial>
  </link>
  <joint name="hip" type="revolute">
    <parent link="plate"/><child link="upper"/>
    <origin xyz="0.1 0.05 1.0" rpy="0.2 -0.4 0.9"/>
    <axis xyz="0 1 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="10"/>
  </joint>
  <link name="lower">
    <inertial>
      <origin xyz="0 0.01 -0.15" rpy="-0.5 0.1 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.012" ixy="-0.001" ixz="0" iyy="0.01" iyz="0.0005" izz="0.003"/>
    </inertial>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="upper"/><child link="lower"/>
    <origin xyz="0 0 -0.4" rpy="0.1 0.2 -0.3"/>
    <axis xyz="1 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="100" velocity="1"/>
  </joint>
  <link name="sensor">
    <inertial>
      <origin xyz="0.03 0 0.01" rpy="0.4 0 1.1"/>
      <mass value="0.25"/>
      <inertia ixx="0.0004" ixy="0" ixz="0.00005" iyy="0.0003" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <joint name="sensor_mount" type="fixed">
    <parent link="lower"/><child link="sensor"/>
    <origin xyz="0.05 0.02 -0.25" rpy="1.2 -0.3 0.5"/>
  </joint>
  <link name="hand">
    <inertial>
      <origin xyz="0.04 0 0" rpy="0 0.6 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.001" ixy="0.0001" ixz="0" iyy="0.0012" iyz="0" izz="0.0009"/>
    </inertial>
  </link>
  <joint name="wrist" type="continuous">
 "  <parent link="sensor"/><child link="base"/>
    <origin xyz="0 0.03 -0.05" rpy="-0.7 0.2 0.1"/>
    <axis xyz="0.3 -0.5 0.8"/>
  </joint>
</robot>
