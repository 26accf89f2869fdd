<?xml version="1.0"?>
<!-- A 2R arm as a calibration leaves it: the elbow's axis 1e-4 rad from the shoulder's,
     and written with length 2. For the URDF form's warnings (tests/expansion/ui). -->
<robot name="calibrated">
  <link name="base"/>
  <link name="upper"/>
  <link name="forearm"/>
  <link name="finger"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/>
    <child link="forearm"/>
    <origin xyz="0.5 0.1 0"/>
    <axis xyz="0.0002 0 2"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <joint name="finger_joint" type="prismatic">
    <parent link="forearm"/>
    <child link="finger"/>
    <origin xyz="0.4 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.05" effort="10" velocity="1"/>
  </joint>
</robot>
