<?xml version="1.0"?>
<!-- A small test robot: a 3-joint planar arm (two revolute joints about z, one prismatic along x) on a
     fixed mount, with a fixed tool frame. Link lengths 0.3 m and 0.2 m; tool 0.05 m past the slider. -->
<robot name="planar_arm">
  <link name="world"/>
  <link name="mount"/>
  <link name="upper"/>
  <link name="fore"/>
  <link name="slider"/>
  <link name="tool"/>
  <link name="camera"/>
  <joint name="mount_fixed" type="fixed">
    <parent link="world"/><child link="mount"/>
    <origin xyz="0.1 0 0.5" rpy="0 0 0"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="mount"/><child link="upper"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" effort="1" velocity="1"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="upper"/><child link="fore"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="fore"/><child link="slider"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.1" effort="1" velocity="1"/>
  </joint>
  <joint name="tool_fixed" type="fixed">
    <parent link="slider"/><child link="tool"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="camera_fixed" type="fixed">
    <parent link="mount"/><child link="camera"/>
    <origin xyz="0 0 0.2" rpy="0 1.5707963267948966 0"/>
  </joint>
</robot>
