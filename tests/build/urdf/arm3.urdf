<?xml version="1.0"?>
<!-- A three-joint arm using what dynsym reads from URDF: joint origins with rpy, a
     revolute, a continuous and a prismatic joint, non-aligned and negative axes, a link
     welded by a fixed joint, inertials with their own origin and rpy, limits, damping. -->
<robot name="arm3">
  <link name="base"/>
  <link name="upper">
    <inertial>
      <origin xyz="0.02 -0.01 0.15" rpy="0.3 -0.2 0.5"/>
      <mass value="1.5"/>
      <inertia ixx="0.03" iyy="0.025" izz="0.01" ixy="0.001" ixz="-0.002" iyz="0.0015"/>
    </inertial>
  </link>
  <link name="fore">
    <inertial>
      <origin xyz="0.1 0.01 0.0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.004" iyy="0.012" izz="0.011" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="sensor">
    <inertial>
      <origin xyz="0.05 0 0.02" rpy="0.1 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0004" iyy="0.0003" izz="0.0002" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="slider">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" iyy="0.001" izz="0.0005" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <origin xyz="0 0 0.2" rpy="0 0 0.4"/>
    <parent link="base"/>
    <child link="upper"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="50" velocity="3"/>
    <dynamics damping="0.2"/>
  </joint>
  <joint name="elbow-1" type="continuous">
    <origin xyz="0.01 0.02 0.3" rpy="1.5707963267948966 0.1 -0.3"/>
    <parent link="upper"/>
    <child link="fore"/>
    <axis xyz="0 0.6 -0.8"/>
  </joint>
  <joint name="sensor_mount" type="fixed">
    <origin xyz="0.2 0 0.01" rpy="0 0.5 0"/>
    <parent link="fore"/>
    <child link="sensor"/>
  </joint>
  <joint name="slide" type="prismatic">
    <origin xyz="0.05 0.0 0.03" rpy="0.2 0 0"/>
    <parent link="sensor"/>
    <child link="slider"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.1" effort="10" velocity="0.5"/>
    <dynamics damping="1.5"/>
  </joint>
</robot>
