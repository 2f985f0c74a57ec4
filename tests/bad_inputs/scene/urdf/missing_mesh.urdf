<?xml version="1.0"?>
<!-- A visual mesh of a package that the scene's package_paths and the environment do not hold. -->
<robot name="arm">
  <link name="base">
    <visual><geometry><mesh filename="package://arm_description/meshes/base.stl"/></geometry></visual>
  </link>
</robot>
