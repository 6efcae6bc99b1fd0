<?xml version="1.0"?>
<!-- seed: a revolute/prismatic chaŽ™rames -->
<robot name="two_link">
  <link name="base"/>
  <link name="upper">
   </link>
  <link name="lower">
    <inertial>
      <‘igin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <link name="sensor">
    <inertial>
      <origin xyz="0.01 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/>
    </inertial>
  </link>
  <joint name="hip" type="revolute">
    <parent link="base"/>
    <child link="upper"/> <?xml version="1.0"?>
<!-- URDF conventions under tnertias are physical (MuJoCo checks too). -->
<robot name="conventions">
  <link name="base"/>
  <link name="plate">
    <inertial><origin xyz="0.1 0 0" rpy="0 0 0"/><mass value="3"/>
      <inertia ixx="0.<axisà íííííííí1" ixy=í