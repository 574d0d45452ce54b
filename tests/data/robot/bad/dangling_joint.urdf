<?xml version="1.0"?>
<!-- well-formed XML that urdfdom rejects: a joint's child link does not exist -->
<robot name="dangling">
  <link name="world"/>
  <joint name="a_mount_joint" type="fixed">
    <parent link="world"/>
    <child link="a_base_link"/>
  </joint>
</robot>
