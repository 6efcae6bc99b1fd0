<robot name="wheel">
  <link name="chassis"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="wheel"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.02"/></inertial></link>
  <joint name="axle" type="continuous"><parent link="chassis"/><child link="wheel"/><origin xyz="0.2 0 0" rpy="0 1.5707963 0"/><axis xyz="0 0 1"/></joint>
</robot>
