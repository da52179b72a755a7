<?xml version="1.0"?>
<!-- Baxter (Rethink Robotics) for the hrc_tree PyBullet simulator: simple shapes only (boxes,
     cylinders), no meshes. Link and joint names, joint origins, axes and limits, masses and the
     arm inertias follow Rethink's baxter_description (BSD-3-Clause, (c) 2013-2015 Rethink
     Robotics); the finger collision boxes are baxter_description's electric-gripper ones (1.8 cm
     closed, 6 cm open; the finger tips are left out). The shapes approximate the links' meshes.
     The pedestal is a 0.6 m column under the base. Left out: the sonar, screen and display links,
     the arms' ITB, range and accelerometer frames, the head collision spheres. -->
<robot name="baxter">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="torso">
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.19" length="0.06"/></geometry>
      <material name="dark_grey"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.14 0 0.29" rpy="0 0 0"/>
      <geometry><box size="0.20 0.44 0.58"/></geometry>
      <material name="dark_grey"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.045 0 0.08" rpy="0 0 0"/>
      <geometry><box size="0.17 0.40 0.16"/></geometry>
      <material name="dark_grey"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.064 0.259 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.16"/></geometry>
      <material name="dark_grey"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.064 -0.259 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.16"/></geometry>
      <material name="dark_grey"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.05 0 0.185" rpy="0 0 0"/>
      <geometry><box size="0.18 0.34 0.05"/></geometry>
      <material name="dark_grey"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.02 0 0.255" rpy="0 0 0"/>
      <geometry><box size="0.12 0.28 0.09"/></geometry>
      <material name="dark_grey"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.05 0 0.43" rpy="0 0 0"/>
      <geometry><box size="0.18 0.14 0.26"/></geometry>
      <material name="dark_grey"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.12 0 0.625" rpy="0 0 0"/>
      <geometry><box size="0.16 0.16 0.13"/></geometry>
      <material name="dark_grey"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.06 0 0.795" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.16"/></geometry>
      <material name="dark_grey"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.19" length="0.06"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.14 0 0.29" rpy="0 0 0"/>
      <geometry><box size="0.20 0.44 0.58"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.045 0 0.08" rpy="0 0 0"/>
      <geometry><box size="0.17 0.40 0.16"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.064 0.259 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.16"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.064 -0.259 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.16"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.05 0 0.185" rpy="0 0 0"/>
      <geometry><box size="0.18 0.34 0.05"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.02 0 0.255" rpy="0 0 0"/>
      <geometry><box size="0.12 0.28 0.09"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.05 0 0.43" rpy="0 0 0"/>
      <geometry><box size="0.18 0.14 0.26"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.12 0 0.625" rpy="0 0 0"/>
      <geometry><box size="0.16 0.16 0.13"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.06 0 0.795" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.16"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="35.336455"/>
      <inertia ixx="1.849155" ixy="-0.000354" ixz="-0.154188" iyy="1.662671" iyz="0.003292" izz="0.802239"/>
    </inertial>
  </link>
  <link name="pedestal">
    <visual>
      <origin xyz="0 0 -0.132" rpy="0 0 0"/>
      <geometry><cylinder radius="0.19" length="0.14"/></geometry>
      <material name="dark_grey"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 -0.43" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.46"/></geometry>
      <material name="dark_grey"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.132" rpy="0 0 0"/>
      <geometry><cylinder radius="0.19" length="0.14"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.43" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.46"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="60.86397744"/>
      <inertia ixx="5.0635929" ixy="0.00103417" ixz="0.80199628" iyy="6.08689388" iyz="0.00105311" izz="4.96191932"/>
    </inertial>
  </link>
  <link name="head">
    <visual>
      <origin xyz="0 0 -0.0133" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.104"/></geometry>
      <material name="dark_grey"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.1012 0 -0.0109" rpy="0 0.1798 0"/>
      <geometry><box size="0.079 0.268 0.188"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.1412 0 -0.0182" rpy="0 0.1798 0"/>
      <geometry><box size="0.002 0.218 0.16"/></geometry>
      <material name="screen_black"><color rgba="0 0 0 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0133" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.104"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.1012 0 -0.0109" rpy="0 0.1798 0"/>
      <geometry><box size="0.079 0.268 0.188"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.547767"/>
      <inertia ixx="0.004641" ixy="0.000159" ixz="0.000242" iyy="0.003295" iyz="-0.001324" izz="0.003415"/>
    </inertial>
  </link>
  <link name="head_camera">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <joint name="torso_t0" type="fixed">
    <parent link="base"/>
    <child link="torso"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="pedestal_fixed" type="fixed">
    <parent link="torso"/>
    <child link="pedestal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="head_pan" type="revolute">
    <parent link="torso"/>
    <child link="head"/>
    <origin xyz="0.06 0 0.686" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3963" upper="1.3963" velocity="10000" effort="50000"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="head_camera" type="fixed">
    <parent link="head"/>
    <child link="head_camera"/>
    <origin xyz="0.12839 0 0.06368" rpy="1.75057 0 1.57079632679"/>
  </joint>
  <link name="right_arm_mount">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="right_upper_shoulder">
    <visual>
      <origin xyz="-0.01 0 0.135" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.21"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.069 0 0.27035" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.07" length="0.26"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.01 0 0.135" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.21"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.069 0 0.27035" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.07" length="0.26"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.01783 0.00086 0.19127" rpy="0 0 0"/>
      <mass value="5.70044"/>
      <inertia ixx="0.04709102262" ixy="0.00012787556" ixz="0.00614870039" iyy="0.03766976455" iyz="0.00078086899" izz="0.03595988478"/>
    </inertial>
  </link>
  <link name="right_lower_shoulder">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.19"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.0575 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.07" length="0.115"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.19"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0575 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.07" length="0.115"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.06845 0.00269 -0.00529" rpy="0 0 0"/>
      <mass value="3.22698"/>
      <inertia ixx="0.01175209419" ixy="-0.00030096398" ixz="0.00207675762" iyy="0.0278859752" iyz="-0.00018821993" izz="0.02078749298"/>
    </inertial>
  </link>
  <link name="right_upper_elbow">
    <visual>
      <origin xyz="0 0 0.051" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.078"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.02 0 0.176" rpy="0 0 0"/>
      <geometry><box size="0.13 0.15 0.172"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.069 0 0.26242" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.065" length="0.16"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.051" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.078"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.02 0 0.176" rpy="0 0 0"/>
      <geometry><box size="0.13 0.15 0.172"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.069 0 0.26242" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.065" length="0.16"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.00276 0.00132 0.18086" rpy="0 0 0"/>
      <mass value="4.31272"/>
      <inertia ixx="0.02661733557" ixy="0.00029270634" ixz="0.00392189887" iyy="0.02844355207" iyz="0.0010838933" izz="0.01248008322"/>
    </inertial>
  </link>
  <link name="right_lower_elbow">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.068" length="0.19"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.045 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.068" length="0.09"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.068" length="0.19"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.045 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.068" length="0.09"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.02611 0.00159 -0.01117" rpy="0 0 0"/>
      <mass value="2.07206"/>
      <inertia ixx="0.00711582686" ixy="0.00036036173" ixz="0.0007459496" iyy="0.01318227876" iyz="-0.00019663418" izz="0.00926852064"/>
    </inertial>
  </link>
  <link name="right_upper_forearm">
    <visual>
      <origin xyz="0 0 0.1085" rpy="0 0 0"/>
      <geometry><cylinder radius="0.072" length="0.253"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.01 0 0.25" rpy="0 0 0"/>
      <geometry><box size="0.09 0.05 0.06"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.1085" rpy="0 0 0"/>
      <geometry><cylinder radius="0.072" length="0.253"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.01 0 0.25" rpy="0 0 0"/>
      <geometry><box size="0.09 0.05 0.06"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.00168 0.0046 0.13952" rpy="0 0 0"/>
      <mass value="2.24665"/>
      <inertia ixx="0.01667742825" ixy="0.00018403705" ixz="0.00018657629" iyy="0.01675457264" iyz="-0.00064732352" izz="0.0037463115"/>
    </inertial>
  </link>
  <link name="right_lower_forearm">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.17"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.084 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.06" length="0.168"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.17"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.084 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.06" length="0.168"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.06041 0.00697 0.006" rpy="0 0 0"/>
      <mass value="1.60979"/>
      <inertia ixx="0.00387607152" ixy="-0.00044384784" ixz="-0.00021115038" iyy="0.00700537914" iyz="0.00015348067" izz="0.0055275524"/>
    </inertial>
  </link>
  <link name="right_wrist">
    <visual>
      <origin xyz="0 0 0.072" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.036"/></geometry>
      <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.072" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.036"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.00198 0.00125 0.01855" rpy="0 0 0"/>
      <mass value="0.35093"/>
      <inertia ixx="0.00025289155" ixy="0.00000575311" ixz="-0.00000159345" iyy="0.0002688601" iyz="-0.00000519818" izz="0.0003074118"/>
    </inertial>
  </link>
  <link name="right_hand">
    <visual>
      <origin xyz="0 0 -0.01175" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.0235"/></geometry>
      <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.01175" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.0235"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.01093 0.00042 -0.01532" rpy="0 0 0"/>
      <mass value="0.19125"/>
      <inertia ixx="0.00017588" ixy="0.00000147073" ixz="0.0000243633" iyy="0.00021166377" iyz="0.00000172689" izz="0.00023745397"/>
    </inertial>
  </link>
  <link name="right_hand_camera">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="right_gripper_base">
    <visual>
      <origin xyz="-0.006 0 -0.001" rpy="0 0 0"/>
      <geometry><box size="0.066 0.106 0.054"/></geometry>
      <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.006 0 -0.001" rpy="0 0 0"/>
      <geometry><box size="0.066 0.106 0.054"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.006 0 -0.001" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000354" ixy="0" ixz="0" iyy="0.000182" iyz="0" izz="0.00039"/>
    </inertial>
  </link>
  <link name="right_gripper">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="r_gripper_l_finger">
    <visual>
      <origin xyz="0 0.01725 0.0615" rpy="0 0 -3.141592653589793"/>
      <geometry><box size="0.01 0.0135 0.1127"/></geometry>
      <material name="grey"><color rgba="0.35 0.35 0.35 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.005 -0.003 0.0083" rpy="0 0 -3.141592653589793"/>
      <geometry><box size="0.01 0.05 0.017"/></geometry>
      <material name="grey"><color rgba="0.35 0.35 0.35 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0.01725 0.0615" rpy="0 0 -3.141592653589793"/>
      <geometry><box size="0.01 0.0135 0.1127"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.005 -0.003 0.0083" rpy="0 0 -3.141592653589793"/>
      <geometry><box size="0.01 0.05 0.017"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0.01725 0.0615" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.15e-05" ixy="0" ixz="0" iyy="2.13e-05" iyz="0" izz="4.7e-07"/>
    </inertial>
  </link>
  <link name="r_gripper_r_finger">
    <visual>
      <origin xyz="0 -0.01725 0.0615" rpy="0 0 -0.0"/>
      <geometry><box size="0.01 0.0135 0.1127"/></geometry>
      <material name="grey"><color rgba="0.35 0.35 0.35 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.005 0.003 0.0083" rpy="0 0 -0.0"/>
      <geometry><box size="0.01 0.05 0.017"/></geometry>
      <material name="grey"><color rgba="0.35 0.35 0.35 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.01725 0.0615" rpy="0 0 -0.0"/>
      <geometry><box size="0.01 0.0135 0.1127"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.005 0.003 0.0083" rpy="0 0 -0.0"/>
      <geometry><box size="0.01 0.05 0.017"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 -0.01725 0.0615" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.15e-05" ixy="0" ixz="0" iyy="2.13e-05" iyz="0" izz="4.7e-07"/>
    </inertial>
  </link>
  <joint name="right_torso_arm_mount" type="fixed">
    <parent link="torso"/>
    <child link="right_arm_mount"/>
    <origin xyz="0.024645 -0.219645 0.118588" rpy="0 0 -0.7854"/>
  </joint>
  <joint name="right_s0" type="revolute">
    <parent link="right_arm_mount"/>
    <child link="right_upper_shoulder"/>
    <origin xyz="0.055695 0 0.011038" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.70167993878" upper="1.70167993878" velocity="1.5" effort="50.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="right_s1" type="revolute">
    <parent link="right_upper_shoulder"/>
    <child link="right_lower_shoulder"/>
    <origin xyz="0.069 0 0.27035" rpy="-1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.147" upper="1.047" velocity="1.5" effort="50.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="right_e0" type="revolute">
    <parent link="right_lower_shoulder"/>
    <child link="right_upper_elbow"/>
    <origin xyz="0.102 0 0" rpy="1.57079632679 0 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05417993878" upper="3.05417993878" velocity="1.5" effort="50.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="right_e1" type="revolute">
    <parent link="right_upper_elbow"/>
    <child link="right_lower_elbow"/>
    <origin xyz="0.069 0 0.26242" rpy="-1.57079632679 -1.57079632679 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="2.618" velocity="1.5" effort="50.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="right_w0" type="revolute">
    <parent link="right_lower_elbow"/>
    <child link="right_upper_forearm"/>
    <origin xyz="0.10359 0 0" rpy="1.57079632679 0 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" velocity="4.0" effort="15.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="right_w1" type="revolute">
    <parent link="right_upper_forearm"/>
    <child link="right_lower_forearm"/>
    <origin xyz="0.01 0 0.2707" rpy="-1.57079632679 -1.57079632679 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="2.094" velocity="4.0" effort="15.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="right_w2" type="revolute">
    <parent link="right_lower_forearm"/>
    <child link="right_wrist"/>
    <origin xyz="0.115975 0 0" rpy="1.57079632679 0 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" velocity="4.0" effort="15.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="right_hand" type="fixed">
    <parent link="right_wrist"/>
    <child link="right_hand"/>
    <origin xyz="0 0 0.11355" rpy="0 0 0"/>
  </joint>
  <joint name="right_hand_camera" type="fixed">
    <parent link="right_hand"/>
    <child link="right_hand_camera"/>
    <origin xyz="0.03825 0.012 0.015355" rpy="0 0 -1.57079633"/>
  </joint>
  <joint name="right_gripper_base" type="fixed">
    <parent link="right_hand"/>
    <child link="right_gripper_base"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
  </joint>
  <joint name="right_endpoint" type="fixed">
    <parent link="right_gripper_base"/>
    <child link="right_gripper"/>
    <origin xyz="0 0 0.1327" rpy="0 0 0"/>
  </joint>
  <joint name="r_gripper_l_finger_joint" type="prismatic">
    <parent link="right_gripper_base"/>
    <child link="r_gripper_l_finger"/>
    <origin xyz="0 -0.0015 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.020833" velocity="5.0" effort="20.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="r_gripper_r_finger_joint" type="prismatic">
    <parent link="right_gripper_base"/>
    <child link="r_gripper_r_finger"/>
    <origin xyz="0 0.0015 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.020833" upper="0.0" velocity="5.0" effort="20.0"/>
    <dynamics damping="0.7" friction="0.0"/>
    <mimic joint="r_gripper_l_finger_joint" multiplier="-1.0"/>
  </joint>
  <link name="left_arm_mount">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="left_upper_shoulder">
    <visual>
      <origin xyz="-0.01 0 0.135" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.21"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.069 0 0.27035" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.07" length="0.26"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.01 0 0.135" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.21"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.069 0 0.27035" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.07" length="0.26"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.01783 0.00086 0.19127" rpy="0 0 0"/>
      <mass value="5.70044"/>
      <inertia ixx="0.04709102262" ixy="0.00012787556" ixz="0.00614870039" iyy="0.03766976455" iyz="0.00078086899" izz="0.03595988478"/>
    </inertial>
  </link>
  <link name="left_lower_shoulder">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.19"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.0575 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.07" length="0.115"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.19"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0575 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.07" length="0.115"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.06845 0.00269 -0.00529" rpy="0 0 0"/>
      <mass value="3.22698"/>
      <inertia ixx="0.01175209419" ixy="-0.00030096398" ixz="0.00207675762" iyy="0.0278859752" iyz="-0.00018821993" izz="0.02078749298"/>
    </inertial>
  </link>
  <link name="left_upper_elbow">
    <visual>
      <origin xyz="0 0 0.051" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.078"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.02 0 0.176" rpy="0 0 0"/>
      <geometry><box size="0.13 0.15 0.172"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.069 0 0.26242" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.065" length="0.16"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.051" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.078"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.02 0 0.176" rpy="0 0 0"/>
      <geometry><box size="0.13 0.15 0.172"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.069 0 0.26242" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.065" length="0.16"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.00276 0.00132 0.18086" rpy="0 0 0"/>
      <mass value="4.31272"/>
      <inertia ixx="0.02661733557" ixy="0.00029270634" ixz="0.00392189887" iyy="0.02844355207" iyz="0.0010838933" izz="0.01248008322"/>
    </inertial>
  </link>
  <link name="left_lower_elbow">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.068" length="0.19"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.045 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.068" length="0.09"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.068" length="0.19"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.045 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.068" length="0.09"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.02611 0.00159 -0.01117" rpy="0 0 0"/>
      <mass value="2.07206"/>
      <inertia ixx="0.00711582686" ixy="0.00036036173" ixz="0.0007459496" iyy="0.01318227876" iyz="-0.00019663418" izz="0.00926852064"/>
    </inertial>
  </link>
  <link name="left_upper_forearm">
    <visual>
      <origin xyz="0 0 0.1085" rpy="0 0 0"/>
      <geometry><cylinder radius="0.072" length="0.253"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.01 0 0.25" rpy="0 0 0"/>
      <geometry><box size="0.09 0.05 0.06"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.1085" rpy="0 0 0"/>
      <geometry><cylinder radius="0.072" length="0.253"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.01 0 0.25" rpy="0 0 0"/>
      <geometry><box size="0.09 0.05 0.06"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.00168 0.0046 0.13952" rpy="0 0 0"/>
      <mass value="2.24665"/>
      <inertia ixx="0.01667742825" ixy="0.00018403705" ixz="0.00018657629" iyy="0.01675457264" iyz="-0.00064732352" izz="0.0037463115"/>
    </inertial>
  </link>
  <link name="left_lower_forearm">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.17"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.084 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.06" length="0.168"/></geometry>
      <material name="baxter_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.17"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.084 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.06" length="0.168"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.06041 0.00697 0.006" rpy="0 0 0"/>
      <mass value="1.60979"/>
      <inertia ixx="0.00387607152" ixy="-0.00044384784" ixz="-0.00021115038" iyy="0.00700537914" iyz="0.00015348067" izz="0.0055275524"/>
    </inertial>
  </link>
  <link name="left_wrist">
    <visual>
      <origin xyz="0 0 0.072" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.036"/></geometry>
      <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.072" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.036"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.00198 0.00125 0.01855" rpy="0 0 0"/>
      <mass value="0.35093"/>
      <inertia ixx="0.00025289155" ixy="0.00000575311" ixz="-0.00000159345" iyy="0.0002688601" iyz="-0.00000519818" izz="0.0003074118"/>
    </inertial>
  </link>
  <link name="left_hand">
    <visual>
      <origin xyz="0 0 -0.01175" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.0235"/></geometry>
      <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.01175" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.0235"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.01093 0.00042 -0.01532" rpy="0 0 0"/>
      <mass value="0.19125"/>
      <inertia ixx="0.00017588" ixy="0.00000147073" ixz="0.0000243633" iyy="0.00021166377" iyz="0.00000172689" izz="0.00023745397"/>
    </inertial>
  </link>
  <link name="left_hand_camera">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="left_gripper_base">
    <visual>
      <origin xyz="-0.006 0 -0.001" rpy="0 0 0"/>
      <geometry><box size="0.066 0.106 0.054"/></geometry>
      <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.006 0 -0.001" rpy="0 0 0"/>
      <geometry><box size="0.066 0.106 0.054"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.006 0 -0.001" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000354" ixy="0" ixz="0" iyy="0.000182" iyz="0" izz="0.00039"/>
    </inertial>
  </link>
  <link name="left_gripper">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1e-08" iyz="0" izz="1e-08"/>
    </inertial>
  </link>
  <link name="l_gripper_l_finger">
    <visual>
      <origin xyz="0 0.01725 0.0615" rpy="0 0 -3.141592653589793"/>
      <geometry><box size="0.01 0.0135 0.1127"/></geometry>
      <material name="grey"><color rgba="0.35 0.35 0.35 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.005 -0.003 0.0083" rpy="0 0 -3.141592653589793"/>
      <geometry><box size="0.01 0.05 0.017"/></geometry>
      <material name="grey"><color rgba="0.35 0.35 0.35 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0.01725 0.0615" rpy="0 0 -3.141592653589793"/>
      <geometry><box size="0.01 0.0135 0.1127"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.005 -0.003 0.0083" rpy="0 0 -3.141592653589793"/>
      <geometry><box size="0.01 0.05 0.017"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0.01725 0.0615" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.15e-05" ixy="0" ixz="0" iyy="2.13e-05" iyz="0" izz="4.7e-07"/>
    </inertial>
  </link>
  <link name="l_gripper_r_finger">
    <visual>
      <origin xyz="0 -0.01725 0.0615" rpy="0 0 -0.0"/>
      <geometry><box size="0.01 0.0135 0.1127"/></geometry>
      <material name="grey"><color rgba="0.35 0.35 0.35 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.005 0.003 0.0083" rpy="0 0 -0.0"/>
      <geometry><box size="0.01 0.05 0.017"/></geometry>
      <material name="grey"><color rgba="0.35 0.35 0.35 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 -0.01725 0.0615" rpy="0 0 -0.0"/>
      <geometry><box size="0.01 0.0135 0.1127"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.005 0.003 0.0083" rpy="0 0 -0.0"/>
      <geometry><box size="0.01 0.05 0.017"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 -0.01725 0.0615" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.15e-05" ixy="0" ixz="0" iyy="2.13e-05" iyz="0" izz="4.7e-07"/>
    </inertial>
  </link>
  <joint name="left_torso_arm_mount" type="fixed">
    <parent link="torso"/>
    <child link="left_arm_mount"/>
    <origin xyz="0.024645 0.219645 0.118588" rpy="0 0 0.7854"/>
  </joint>
  <joint name="left_s0" type="revolute">
    <parent link="left_arm_mount"/>
    <child link="left_upper_shoulder"/>
    <origin xyz="0.055695 0 0.011038" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.70167993878" upper="1.70167993878" velocity="1.5" effort="50.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="left_s1" type="revolute">
    <parent link="left_upper_shoulder"/>
    <child link="left_lower_shoulder"/>
    <origin xyz="0.069 0 0.27035" rpy="-1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.147" upper="1.047" velocity="1.5" effort="50.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="left_e0" type="revolute">
    <parent link="left_lower_shoulder"/>
    <child link="left_upper_elbow"/>
    <origin xyz="0.102 0 0" rpy="1.57079632679 0 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05417993878" upper="3.05417993878" velocity="1.5" effort="50.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="left_e1" type="revolute">
    <parent link="left_upper_elbow"/>
    <child link="left_lower_elbow"/>
    <origin xyz="0.069 0 0.26242" rpy="-1.57079632679 -1.57079632679 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="2.618" velocity="1.5" effort="50.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="left_w0" type="revolute">
    <parent link="left_lower_elbow"/>
    <child link="left_upper_forearm"/>
    <origin xyz="0.10359 0 0" rpy="1.57079632679 0 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" velocity="4.0" effort="15.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="left_w1" type="revolute">
    <parent link="left_upper_forearm"/>
    <child link="left_lower_forearm"/>
    <origin xyz="0.01 0 0.2707" rpy="-1.57079632679 -1.57079632679 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="2.094" velocity="4.0" effort="15.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="left_w2" type="revolute">
    <parent link="left_lower_forearm"/>
    <child link="left_wrist"/>
    <origin xyz="0.115975 0 0" rpy="1.57079632679 0 1.57079632679"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" velocity="4.0" effort="15.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="left_hand" type="fixed">
    <parent link="left_wrist"/>
    <child link="left_hand"/>
    <origin xyz="0 0 0.11355" rpy="0 0 0"/>
  </joint>
  <joint name="left_hand_camera" type="fixed">
    <parent link="left_hand"/>
    <child link="left_hand_camera"/>
    <origin xyz="0.03825 0.012 0.015355" rpy="0 0 -1.57079633"/>
  </joint>
  <joint name="left_gripper_base" type="fixed">
    <parent link="left_hand"/>
    <child link="left_gripper_base"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
  </joint>
  <joint name="left_endpoint" type="fixed">
    <parent link="left_gripper_base"/>
    <child link="left_gripper"/>
    <origin xyz="0 0 0.1327" rpy="0 0 0"/>
  </joint>
  <joint name="l_gripper_l_finger_joint" type="prismatic">
    <parent link="left_gripper_base"/>
    <child link="l_gripper_l_finger"/>
    <origin xyz="0 -0.0015 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.020833" velocity="5.0" effort="20.0"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>
  <joint name="l_gripper_r_finger_joint" type="prismatic">
    <parent link="left_gripper_base"/>
    <child link="l_gripper_r_finger"/>
    <origin xyz="0 0.0015 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.020833" upper="0.0" velocity="5.0" effort="20.0"/>
    <dynamics damping="0.7" friction="0.0"/>
    <mimic joint="l_gripper_l_finger_joint" multiplier="-1.0"/>
  </joint>
</robot>
