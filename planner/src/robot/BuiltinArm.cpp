#include "gitstar/planner/robot/BuiltinArm.h"

// The text below is planner/robots/gitstar_panda7.urdf verbatim; test_robot_builtin_arm checks that the two
// stay identical, so edit the .urdf and paste it here.

namespace gitstar
{
    namespace robot
    {
        std::string builtinArmUrdf()
        {
            return R"gitstar(<?xml version="1.0"?>
<!-- gitstar_panda7: our own 7-DoF arm with the Franka Emika Panda's public kinematics (modified DH
     parameters) and joint limits. Collision shapes are simple: a <collision> whose name starts with
     "capsule" turns its cylinder into a capsule (cylinder of that length plus hemispherical caps). -->
<robot name="gitstar_panda7">
  <link name="panda_link0">
    <collision name="capsule_0">
      <origin xyz="0 0 0.115" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.13"/></geometry>
    </collision>
  </link>
  <link name="panda_link1">
    <collision name="capsule_0">
      <origin xyz="0 0 -0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.19"/></geometry>
    </collision>
  </link>
  <link name="panda_link2">
    <collision name="capsule_0">
      <origin xyz="0 -0.085 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.07" length="0.17"/></geometry>
    </collision>
  </link>
  <link name="panda_link3">
    <collision name="capsule_0">
      <origin xyz="0 0 -0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.15"/></geometry>
    </collision>
    <collision name="capsule_1">
      <origin xyz="0.04125 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.065" length="0.0825"/></geometry>
    </collision>
  </link>
  <link name="panda_link4">
    <collision name="capsule_0">
      <origin xyz="-0.04125 0.05 0" rpy="-0.8809962820612885 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.065" length="0.129639"/></geometry>
    </collision>
  </link>
  <link name="panda_link5">
    <collision name="capsule_0">
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.28"/></geometry>
    </collision>
  </link>
  <link name="panda_link6">
    <collision name="capsule_0">
      <origin xyz="0.044 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.088"/></geometry>
    </collision>
  </link>
  <link name="panda_link7">
    <collision name="capsule_0">
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" velocity="2.175" effort="87"/>
  </joint>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" velocity="2.175" effort="87"/>
  </joint>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" velocity="2.61" effort="12"/>
  </joint>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="panda_link8"/>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="panda_hand">
    <collision name="palm">
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.065 0.2 0.06"/></geometry>
    </collision>
    <collision name="left_finger">
      <origin xyz="0 0.03 0.085" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.05"/></geometry>
    </collision>
    <collision name="right_finger">
      <origin xyz="0 -0.03 0.085" rpy="0 0 0"/>
      <geometry><box size="0.02 0.02 0.05"/></geometry>
    </collision>
  </link>
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
  </joint>
  <!-- Tool centre point between the fingertips. -->
  <link name="panda_tcp"/>
  <joint name="panda_tcp_joint" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_tcp"/>
    <origin xyz="0 0 0.105" rpy="0 0 0"/>
  </joint>
</robot>
)gitstar";
        }

        std::vector<std::pair<std::string, std::string>> builtinArmAllowedCollisions()
        {
            // The wrist: link5's forearm capsule and link7's flange capsule meet around joint 6.
            return {{"panda_link5", "panda_link7"}};
        }
    }  // namespace robot
}  // namespace gitstar
