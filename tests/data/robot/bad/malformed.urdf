<?xml version="1.0"?>
<!-- the visual element of a_base_link is never closed -->
<robot name="malformed">
  <link name="world"/>
  <link name="a_base_link">
    <visual>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
  </link>
</robot>
