<?xml version="1.0"?>
<!-- The single-wheel test bed: a carriage along the bin (x), a vertical joint carrying the
     normal load, a driven wheel about y. Written by single_wheel_rig_urdf()
     (src/core/coupling/bullet_single_wheel_rig.cpp); the root frame is the wheel centre's start. -->
<robot name="single_wheel_rig">
  <link name="rig_base">
    <visual>
      <origin xyz="0 0 0.125"/>
      <geometry><box size="0.20000000000000001 0.02 0.010000000000000002"/></geometry>
    </visual>
  </link>
  <joint name="carriage_joint" type="prismatic">
    <parent link="rig_base"/>
    <child link="carriage"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="2000" velocity="1"/>
  </joint>
  <link name="carriage">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00033333333333333332" ixy="0" ixz="0" iyy="0.0017333333333333335" iyz="0" izz="0.0019333333333333336"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.10000000000000001"/>
      <geometry><box size="0.10000000000000001 0.040000000000000001 0.020000000000000004"/></geometry>
    </visual>
  </link>
  <joint name="sinkage_joint" type="prismatic">
    <parent link="carriage"/>
    <child link="mount"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.20000000000000001" upper="0.20000000000000001" effort="0" velocity="1"/>
    <dynamics damping="20"/>
  </joint>
  <link name="mount">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00017083333333333336" ixy="0" ixz="0" iyy="0.00020833333333333337" iyz="0" izz="0.00017083333333333336"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.050000000000000003"/>
      <geometry><box size="0.014999999999999999 0.014999999999999999 0.10000000000000001"/></geometry>
    </visual>
  </link>
  <joint name="wheel_joint" type="continuous">
    <parent link="mount"/>
    <child link="wheel"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="100" velocity="50"/>
  </joint>
  <link name="wheel">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00037916666666666676" ixy="0" ixz="0" iyy="0.00062500000000000012" iyz="0" izz="0.00037916666666666676"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.050000000000000003" length="0.040000000000000001"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.050000000000000003" length="0.040000000000000001"/></geometry>
    </collision>
  </link>
</robot>
