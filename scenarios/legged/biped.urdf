<?xml version="1.0"?>
<!-- Written by make_legged.py. -->
<robot name="biped">
  <link name="pelvis">
    <inertial><origin xyz="0 0 0.1"/><mass value="10.0"/>
      <inertia ixx="0.15" ixy="0" ixz="0" iyy="0.108333" iyz="0" izz="0.108333"/></inertial>
  </link>
  <joint name="l_hip_roll" type="revolute"><parent link="pelvis"/><child link="l_hip"/><origin xyz="0 0.09 0"/><axis xyz="1 0 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="l_hip">
    <inertial><origin xyz="0 0 0"/><mass value="0.8"/>
      <inertia ixx="0.000853333" ixy="0" ixz="0" iyy="0.000853333" iyz="0" izz="0.000853333"/></inertial>
  </link>
  <joint name="l_hip_pitch" type="revolute"><parent link="l_hip"/><child link="l_thigh"/><origin xyz="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="l_thigh">
    <inertial><origin xyz="0 0 -0.2"/><mass value="3.0"/>
      <inertia ixx="0.0425" ixy="0" ixz="0" iyy="0.0425" iyz="0" izz="0.005"/></inertial>
  </link>
  <joint name="l_knee" type="revolute"><parent link="l_thigh"/><child link="l_shin"/><origin xyz="0 0 -0.4"/><axis xyz="0 1 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="l_shin">
    <inertial><origin xyz="0 0 -0.2"/><mass value="2.0"/>
      <inertia ixx="0.0277333" ixy="0" ixz="0" iyy="0.0277333" iyz="0" izz="0.00213333"/></inertial>
  </link>
  <joint name="l_ankle_pitch" type="revolute"><parent link="l_shin"/><child link="l_ankle"/><origin xyz="0 0 -0.4"/><axis xyz="0 1 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="l_ankle">
    <inertial><origin xyz="0 0 0"/><mass value="0.3"/>
      <inertia ixx="0.000125" ixy="0" ixz="0" iyy="0.000125" iyz="0" izz="0.000125"/></inertial>
  </link>
  <joint name="l_ankle_roll" type="revolute"><parent link="l_ankle"/><child link="l_foot"/><origin xyz="0 0 0"/><axis xyz="1 0 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="l_foot">
    <inertial><origin xyz="0.03 0 -0.045"/><mass value="0.8"/>
      <inertia ixx="0.00102" ixy="0" ixz="0" iyy="0.00328667" iyz="0" izz="0.00418667"/></inertial>
    <collision><origin xyz="0.03 0 -0.045"/><geometry><box size="0.22 0.12 0.03"/></geometry></collision>
  </link>
  <joint name="r_hip_roll" type="revolute"><parent link="pelvis"/><child link="r_hip"/><origin xyz="0 -0.09 0"/><axis xyz="1 0 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="r_hip">
    <inertial><origin xyz="0 0 0"/><mass value="0.8"/>
      <inertia ixx="0.000853333" ixy="0" ixz="0" iyy="0.000853333" iyz="0" izz="0.000853333"/></inertial>
  </link>
  <joint name="r_hip_pitch" type="revolute"><parent link="r_hip"/><child link="r_thigh"/><origin xyz="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="r_thigh">
    <inertial><origin xyz="0 0 -0.2"/><mass value="3.0"/>
      <inertia ixx="0.0425" ixy="0" ixz="0" iyy="0.0425" iyz="0" izz="0.005"/></inertial>
  </link>
  <joint name="r_knee" type="revolute"><parent link="r_thigh"/><child link="r_shin"/><origin xyz="0 0 -0.4"/><axis xyz="0 1 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="r_shin">
    <inertial><origin xyz="0 0 -0.2"/><mass value="2.0"/>
      <inertia ixx="0.0277333" ixy="0" ixz="0" iyy="0.0277333" iyz="0" izz="0.00213333"/></inertial>
  </link>
  <joint name="r_ankle_pitch" type="revolute"><parent link="r_shin"/><child link="r_ankle"/><origin xyz="0 0 -0.4"/><axis xyz="0 1 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="r_ankle">
    <inertial><origin xyz="0 0 0"/><mass value="0.3"/>
      <inertia ixx="0.000125" ixy="0" ixz="0" iyy="0.000125" iyz="0" izz="0.000125"/></inertial>
  </link>
  <joint name="r_ankle_roll" type="revolute"><parent link="r_ankle"/><child link="r_foot"/><origin xyz="0 0 0"/><axis xyz="1 0 0"/><limit lower="-3.2" upper="3.2" effort="50" velocity="20"/></joint>
  <link name="r_foot">
    <inertial><origin xyz="0.03 0 -0.045"/><mass value="0.8"/>
      <inertia ixx="0.00102" ixy="0" ixz="0" iyy="0.00328667" iyz="0" izz="0.00418667"/></inertial>
    <collision><origin xyz="0.03 0 -0.045"/><geometry><box size="0.22 0.12 0.03"/></geometry></collision>
  </link>
</robot>
