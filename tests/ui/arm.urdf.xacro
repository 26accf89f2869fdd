<?xml version="1.0"?>
<!-- A xacro file, which the URDF form does not read (run xacro first): tests/expansion/ui. -->
<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="reach" value="0.5"/>
  <link name="base"/>
  <link name="tool"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child link="tool"/>
    <origin xyz="${reach} 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
