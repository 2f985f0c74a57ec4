<?xml version="1.0"?>
<!-- A free-flying base: a floating joint, which a scene's robot refuses. -->
<robot name="drone">
  <link name="world"/>
  <link name="body"><visual><geometry><box size="0.4 0.4 0.1"/></geometry></visual></link>
  <joint name="free_flyer" type="floating">
    <parent link="world"/><child link="body"/>
  </joint>
</robot>
