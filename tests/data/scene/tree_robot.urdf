<?xml version="1.0"?>
<!-- A small tree robot for tests: a prismatic lift, a continuous turntable and two fixed-mounted
     revolute fingers on one palm, so FK covers every joint type and a branch. -->
<robot name="tree_robot">
  <link name="base">
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.4 0.4 0.1"/></geometry></collision>
  </link>
  <link name="mast">
    <collision name="capsule_mast"><origin xyz="0 0 0.3"/><geometry><cylinder radius="0.05" length="0.4"/></geometry></collision>
  </link>
  <joint name="lift" type="prismatic">
    <parent link="base"/><child link="mast"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.5" velocity="1" effort="10"/>
  </joint>
  <link name="turntable">
    <collision><origin xyz="0 0 0"/><geometry><cylinder radius="0.1" length="0.02"/></geometry></collision>
  </link>
  <joint name="turn" type="continuous">
    <parent link="mast"/><child link="turntable"/>
    <origin xyz="0 0 0.6"/><axis xyz="0 0 1"/>
  </joint>
  <link name="palm">
    <collision><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <joint name="palm_mount" type="fixed">
    <parent link="turntable"/><child link="palm"/>
    <origin xyz="0.3 0 0"/>
  </joint>
  <link name="finger_left">
    <collision><origin xyz="0.1 0 0"/><geometry><box size="0.2 0.02 0.02"/></geometry></collision>
  </link>
  <joint name="left" type="revolute">
    <parent link="palm"/><child link="finger_left"/>
    <origin xyz="0 0.05 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" velocity="1" effort="1"/>
  </joint>
  <link name="finger_right">
    <collision><origin xyz="0.1 0 0"/><geometry><box size="0.2 0.02 0.02"/></geometry></collision>
  </link>
  <joint name="right" type="revolute">
    <parent link="palm"/><child link="finger_right"/>
    <origin xyz="0 -0.05 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" velocity="1" effort="1"/>
  </joint>
</robot>
