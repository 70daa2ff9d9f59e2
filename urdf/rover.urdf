<?xml version="1.0"?>
<!-- A small four-wheel skid-steer rover for a soil bin of mm grains: a 0.30 x 0.20 x 0.06 m chassis
     of 4 kg on four driven wheels of radius 5 cm and width 4 cm (0.3 kg each), wheelbase 0.20 m,
     track 0.26 m (wheel centres). The wheels are the links named *_wheel; their collision cylinders
     become DEM boundaries (grousers are a wheel parameter, not URDF). base_link's frame is the
     chassis centre; the wheel centres lie 4 cm below it. Joint efforts are the motors' torque
     limits (N m). -->
<robot name="rover">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.014533333333333333" ixy="0" ixz="0" iyy="0.031199999999999999" iyz="0" izz="0.043333333333333335"/>
    </inertial>
    <visual>
      <geometry><box size="0.30 0.20 0.06"/></geometry>
    </visual>
    <collision>
      <geometry><box size="0.30 0.20 0.06"/></geometry>
    </collision>
  </link>

  <link name="front_left_wheel">
    <inertial>
      <mass value="0.3"/>
      <inertia ixx="0.000227500" ixy="0" ixz="0" iyy="0.000375" iyz="0" izz="0.000227500"/>
    </inertial>
    <visual><origin rpy="-1.5707963267948966 0 0"/><geometry><cylinder radius="0.05" length="0.04"/></geometry></visual>
    <collision><origin rpy="-1.5707963267948966 0 0"/><geometry><cylinder radius="0.05" length="0.04"/></geometry></collision>
  </link>
  <joint name="front_left_wheel_joint" type="continuous">
    <parent link="base_link"/><child link="front_left_wheel"/>
    <origin xyz="0.10 0.13 -0.04"/><axis xyz="0 1 0"/><limit effort="5" velocity="20"/>
  </joint>

  <link name="front_right_wheel">
    <inertial>
      <mass value="0.3"/>
      <inertia ixx="0.000227500" ixy="0" ixz="0" iyy="0.000375" iyz="0" izz="0.000227500"/>
    </inertial>
    <visual><origin rpy="-1.5707963267948966 0 0"/><geometry><cylinder radius="0.05" length="0.04"/></geometry></visual>
    <collision><origin rpy="-1.5707963267948966 0 0"/><geometry><cylinder radius="0.05" length="0.04"/></geometry></collision>
  </link>
  <joint name="front_right_wheel_joint" type="continuous">
    <parent link="base_link"/><child link="front_right_wheel"/>
    <origin xyz="0.10 -0.13 -0.04"/><axis xyz="0 1 0"/><limit effort="5" velocity="20"/>
  </joint>

  <link name="rear_left_wheel">
    <inertial>
      <mass value="0.3"/>
      <inertia ixx="0.000227500" ixy="0" ixz="0" iyy="0.000375" iyz="0" izz="0.000227500"/>
    </inertial>
    <visual><origin rpy="-1.5707963267948966 0 0"/><geometry><cylinder radius="0.05" length="0.04"/></geometry></visual>
    <collision><origin rpy="-1.5707963267948966 0 0"/><geometry><cylinder radius="0.05" length="0.04"/></geometry></collision>
  </link>
  <joint name="rear_left_wheel_joint" type="continuous">
    <parent link="base_link"/><child link="rear_left_wheel"/>
    <origin xyz="-0.10 0.13 -0.04"/><axis xyz="0 1 0"/><limit effort="5" velocity="20"/>
  </joint>

  <link name="rear_right_wheel">
    <inertial>
      <mass value="0.3"/>
      <inertia ixx="0.000227500" ixy="0" ixz="0" iyy="0.000375" iyz="0" izz="0.000227500"/>
    </inertial>
    <visual><origin rpy="-1.5707963267948966 0 0"/><geometry><cylinder radius="0.05" length="0.04"/></geometry></visual>
    <collision><origin rpy="-1.5707963267948966 0 0"/><geometry><cylinder radius="0.05" length="0.04"/></geometry></collision>
  </link>
  <joint name="rear_right_wheel_joint" type="continuous">
    <parent link="base_link"/><child link="rear_right_wheel"/>
    <origin xyz="-0.10 -0.13 -0.04"/><axis xyz="0 1 0"/><limit effort="5" velocity="20"/>
  </joint>
</robot>
