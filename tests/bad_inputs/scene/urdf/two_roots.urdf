<?xml version="1.0"?>
<!-- Two links without a parent. -->
<robot name="pair">
  <link name="a"/>
  <link name="b"/>
</robot>
