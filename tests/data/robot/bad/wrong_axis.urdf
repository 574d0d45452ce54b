<?xml version="1.0"?>
<!-- the elbow turns about x, not z -->
<robot name="one_arm">
  <link name="world"/>
  <joint name="a_mount_joint" type="fixed"><parent link="world"/><child link="a_base_link"/></joint>
  <link name="a_base_link"/>
  <joint name="a_shoulder_pan_joint" type="revolute">
    <parent link="a_base_link"/><child link="a_shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.14" effort="150"/>
  </joint>
  <link name="a_shoulder_link"/>
  <joint name="a_shoulder_lift_joint" type="revolute">
    <parent link="a_shoulder_link"/><child link="a_upper_arm_link"/>
    <origin xyz="0 0 0.1625" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.14" effort="150"/>
  </joint>
  <link name="a_upper_arm_link"/>
  <joint name="a_elbow_joint" type="revolute">
    <parent link="a_upper_arm_link"/><child link="a_forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.14" effort="150"/>
  </joint>
  <link name="a_forearm_link"/>
  <joint name="a_wrist_1_joint" type="revolute">
    <parent link="a_forearm_link"/><child link="a_wrist_1_link"/>
    <origin xyz="-0.3922 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.14" effort="150"/>
  </joint>
  <link name="a_wrist_1_link"/>
  <joint name="a_wrist_2_joint" type="revolute">
    <parent link="a_wrist_1_link"/><child link="a_wrist_2_link"/>
    <origin xyz="0 0 0.1333" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.14" effort="150"/>
  </joint>
  <link name="a_wrist_2_link"/>
  <joint name="a_wrist_3_joint" type="revolute">
    <parent link="a_wrist_2_link"/><child link="a_wrist_3_link"/>
    <origin xyz="0 0 0.0997" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.14" effort="150"/>
  </joint>
  <link name="a_wrist_3_link"/>
  <joint name="a_flange_joint" type="fixed"><parent link="a_wrist_3_link"/><child link="a_flange"/>
    <origin xyz="0 0 0.0996"/></joint>
  <link name="a_flange"/>
  <joint name="a_tcp_joint" type="fixed"><parent link="a_flange"/><child link="a_tcp"/>
    <origin xyz="0 0 0.16" rpy="0 -1.5707963267948966 0"/></joint>
  <link name="a_tcp"/>
</robot>
