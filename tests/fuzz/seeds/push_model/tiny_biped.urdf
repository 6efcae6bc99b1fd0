<?xml version="1.0"?>
<!-- A 5-link, 4-joint biped with 12-triangle box meshes: the push-spec fuzz seeds' model (the bundled
     biped12 reads 7 MB of meshes per input, too slow to fuzz). -->
<robot name="tiny_biped">
  <link name="base">
    <inertial><origin xyz="0 0 0.3"/><mass value="2"/><inertia ixx="0.02" iyy="0.02" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.3"/><geometry><mesh filename="body.stl"/></geometry></collision>
  </link>
  <link name="leg_L">
    <inertial><origin xyz="0 0 0.15"/><mass value="0.5"/><inertia ixx="0.004" iyy="0.004" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="foot_L">
    <inertial><mass value="0.1"/><inertia ixx="0.0001" iyy="0.0001" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><mesh filename="foot.stl"/></geometry></collision>
  </link>
  <link name="leg_R">
    <inertial><origin xyz="0 0 0.15"/><mass value="0.5"/><inertia ixx="0.004" iyy="0.004" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="foot_R">
    <inertial><mass value="0.1"/><inertia ixx="0.0001" iyy="0.0001" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><mesh filename="foot.stl"/></geometry></collision>
  </link>
  <joint name="pitch_L" type="revolute"><parent link="base"/><child link="leg_L"/><origin xyz="0 0.05 0.01"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="10"/></joint>
  <joint name="roll_L" type="revolute"><parent link="leg_L"/><child link="foot_L"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="10" velocity="10"/></joint>
  <joint name="pitch_R" type="revolute"><parent link="base"/><child link="leg_R"/><origin xyz="0 -0.05 0.01"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="10"/></joint>
  <joint name="roll_R" type="revolute"><parent link="leg_R"/><child link="foot_R"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="10" velocity="10"/></joint>
</robot>
