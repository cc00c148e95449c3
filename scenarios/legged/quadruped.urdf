<?xml version="1.0"?>
<!-- Written by make_legged.py (masses and dimensions after the Unitree A1). -->
<robot name="quadruped">
  <link name="trunk">
    <inertial><origin xyz="0 0 0"/><mass value="4.713"/>
      <inertia ixx="0.0198857" ixy="0" ixz="0" iyy="0.0331029" iyz="0" izz="0.0427803"/></inertial>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.267 0.194 0.114"/></geometry></collision>
  </link>
  <joint name="FR_hip_joint" type="revolute"><parent link="trunk"/><child link="FR_hip"/><origin xyz="0.183 -0.047 0"/><axis xyz="1 0 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="FR_hip">
    <inertial><origin xyz="0 0 0"/><mass value="0.696"/>
      <inertia ixx="0.0007424" ixy="0" ixz="0" iyy="0.0007424" iyz="0" izz="0.0007424"/></inertial>
  </link>
  <joint name="FR_thigh_joint" type="revolute"><parent link="FR_hip"/><child link="FR_thigh"/><origin xyz="0 -0.08505 0"/><axis xyz="0 1 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="FR_thigh">
    <inertial><origin xyz="0 0 -0.1"/><mass value="1.013"/>
      <inertia ixx="0.00345264" ixy="0" ixz="0" iyy="0.00351173" iyz="0" izz="0.000211042"/></inertial>
  </link>
  <joint name="FR_calf_joint" type="revolute"><parent link="FR_thigh"/><child link="FR_calf"/><origin xyz="0 0 -0.2"/><axis xyz="0 1 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="FR_calf">
    <inertial><origin xyz="0 0 -0.1"/><mass value="0.166"/>
      <inertia ixx="0.000558867" ixy="0" ixz="0" iyy="0.000558867" iyz="0" izz="1.10667e-05"/></inertial>
  </link>
  <joint name="FR_foot_fixed" type="fixed"><parent link="FR_calf"/><child link="FR_foot"/><origin xyz="0 0 -0.2"/></joint>
  <link name="FR_foot">
    <inertial><origin xyz="0 0 0"/><mass value="0.06"/>
      <inertia ixx="1.6e-05" ixy="0" ixz="0" iyy="1.6e-05" iyz="0" izz="1.6e-05"/></inertial>
    <collision><origin xyz="0 0 0"/><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
  <joint name="FL_hip_joint" type="revolute"><parent link="trunk"/><child link="FL_hip"/><origin xyz="0.183 0.047 0"/><axis xyz="1 0 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="FL_hip">
    <inertial><origin xyz="0 0 0"/><mass value="0.696"/>
      <inertia ixx="0.0007424" ixy="0" ixz="0" iyy="0.0007424" iyz="0" izz="0.0007424"/></inertial>
  </link>
  <joint name="FL_thigh_joint" type="revolute"><parent link="FL_hip"/><child link="FL_thigh"/><origin xyz="0 0.08505 0"/><axis xyz="0 1 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="FL_thigh">
    <inertial><origin xyz="0 0 -0.1"/><mass value="1.013"/>
      <inertia ixx="0.00345264" ixy="0" ixz="0" iyy="0.00351173" iyz="0" izz="0.000211042"/></inertial>
  </link>
  <joint name="FL_calf_joint" type="revolute"><parent link="FL_thigh"/><child link="FL_calf"/><origin xyz="0 0 -0.2"/><axis xyz="0 1 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="FL_calf">
    <inertial><origin xyz="0 0 -0.1"/><mass value="0.166"/>
      <inertia ixx="0.000558867" ixy="0" ixz="0" iyy="0.000558867" iyz="0" izz="1.10667e-05"/></inertial>
  </link>
  <joint name="FL_foot_fixed" type="fixed"><parent link="FL_calf"/><child link="FL_foot"/><origin xyz="0 0 -0.2"/></joint>
  <link name="FL_foot">
    <inertial><origin xyz="0 0 0"/><mass value="0.06"/>
      <inertia ixx="1.6e-05" ixy="0" ixz="0" iyy="1.6e-05" iyz="0" izz="1.6e-05"/></inertial>
    <collision><origin xyz="0 0 0"/><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
  <joint name="RR_hip_joint" type="revolute"><parent link="trunk"/><child link="RR_hip"/><origin xyz="-0.183 -0.047 0"/><axis xyz="1 0 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="RR_hip">
    <inertial><origin xyz="0 0 0"/><mass value="0.696"/>
      <inertia ixx="0.0007424" ixy="0" ixz="0" iyy="0.0007424" iyz="0" izz="0.0007424"/></inertial>
  </link>
  <joint name="RR_thigh_joint" type="revolute"><parent link="RR_hip"/><child link="RR_thigh"/><origin xyz="0 -0.08505 0"/><axis xyz="0 1 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="RR_thigh">
    <inertial><origin xyz="0 0 -0.1"/><mass value="1.013"/>
      <inertia ixx="0.00345264" ixy="0" ixz="0" iyy="0.00351173" iyz="0" izz="0.000211042"/></inertial>
  </link>
  <joint name="RR_calf_joint" type="revolute"><parent link="RR_thigh"/><child link="RR_calf"/><origin xyz="0 0 -0.2"/><axis xyz="0 1 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="RR_calf">
    <inertial><origin xyz="0 0 -0.1"/><mass value="0.166"/>
      <inertia ixx="0.000558867" ixy="0" ixz="0" iyy="0.000558867" iyz="0" izz="1.10667e-05"/></inertial>
  </link>
  <joint name="RR_foot_fixed" type="fixed"><parent link="RR_calf"/><child link="RR_foot"/><origin xyz="0 0 -0.2"/></joint>
  <link name="RR_foot">
    <inertial><origin xyz="0 0 0"/><mass value="0.06"/>
      <inertia ixx="1.6e-05" ixy="0" ixz="0" iyy="1.6e-05" iyz="0" izz="1.6e-05"/></inertial>
    <collision><origin xyz="0 0 0"/><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
  <joint name="RL_hip_joint" type="revolute"><parent link="trunk"/><child link="RL_hip"/><origin xyz="-0.183 0.047 0"/><axis xyz="1 0 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="RL_hip">
    <inertial><origin xyz="0 0 0"/><mass value="0.696"/>
      <inertia ixx="0.0007424" ixy="0" ixz="0" iyy="0.0007424" iyz="0" izz="0.0007424"/></inertial>
  </link>
  <joint name="RL_thigh_joint" type="revolute"><parent link="RL_hip"/><child link="RL_thigh"/><origin xyz="0 0.08505 0"/><axis xyz="0 1 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="RL_thigh">
    <inertial><origin xyz="0 0 -0.1"/><mass value="1.013"/>
      <inertia ixx="0.00345264" ixy="0" ixz="0" iyy="0.00351173" iyz="0" izz="0.000211042"/></inertial>
  </link>
  <joint name="RL_calf_joint" type="revolute"><parent link="RL_thigh"/><child link="RL_calf"/><origin xyz="0 0 -0.2"/><axis xyz="0 1 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="RL_calf">
    <inertial><origin xyz="0 0 -0.1"/><mass value="0.166"/>
      <inertia ixx="0.000558867" ixy="0" ixz="0" iyy="0.000558867" iyz="0" izz="1.10667e-05"/></inertial>
  </link>
  <joint name="RL_foot_fixed" type="fixed"><parent link="RL_calf"/><child link="RL_foot"/><origin xyz="0 0 -0.2"/></joint>
  <link name="RL_foot">
    <inertial><origin xyz="0 0 0"/><mass value="0.06"/>
      <inertia ixx="1.6e-05" ixy="0" ixz="0" iyy="1.6e-05" iyz="0" izz="1.6e-05"/></inertial>
    <collision><origin xyz="0 0 0"/><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
</robot>
