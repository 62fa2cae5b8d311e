#include <gtest/gtest.h>

#include <stdexcept>

#include "gitstar/planner/timing/RobotJointLimits.h"

using namespace gitstar::timing;

namespace
{
    const char *const kUrdf = R"(<?xml version="1.0"?>
<robot name="two">
  <link name="base"/><link name="a"/><link name="b"/><link name="tool"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1.5" effort="10"/></joint>
  <joint name="slide" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.5" velocity="0.25" effort="10"/></joint>
  <joint name="flange" type="fixed"><parent link="b"/><child link="tool"/></joint>
</robot>)";
}  // namespace

TEST(TimingRobotLimits, UrdfGivesVelocitiesOfMovingJoints)
{
    const JointLimitTable table = readUrdfJointLimits(kUrdf);
    ASSERT_EQ(table.size(), 2u) << "fixed joints have no limits";
    EXPECT_DOUBLE_EQ(table.at("shoulder").maxVelocity, 1.5);
    EXPECT_DOUBLE_EQ(table.at("slide").maxVelocity, 0.25);
    EXPECT_EQ(table.at("shoulder").maxAcceleration, 0.0) << "URDF cannot state accelerations";
    EXPECT_THROW(readUrdfJointLimits("<robot"), std::invalid_argument);
}

TEST(TimingRobotLimits, MoveItYamlOverridesCompleteTheUrdf)
{
    const JointLimitTable overrides = parseJointLimitsYaml(R"(
joint_limits:
  shoulder: {has_velocity_limits: true, max_velocity: 1.0, has_acceleration_limits: true, max_acceleration: 4.0}
  slide: {has_velocity_limits: false, max_velocity: 9.0, has_acceleration_limits: true, max_acceleration: 2.0}
)");
    const JointLimits limits = limitsForJoints({"shoulder", "slide"}, readUrdfJointLimits(kUrdf), overrides);
    EXPECT_DOUBLE_EQ(limits.maxVelocity[0], 1.0);
    EXPECT_DOUBLE_EQ(limits.maxAcceleration[0], 4.0);
    EXPECT_DOUBLE_EQ(limits.maxVelocity[1], 0.25) << "a false has_velocity_limits keeps the URDF value";
    EXPECT_DOUBLE_EQ(limits.maxAcceleration[1], 2.0);
}

TEST(TimingRobotLimits, MalformedYamlNamesTheField)
{
    try
    {
        parseJointLimitsYaml("joint_limits:\n  shoulder: {max_acceleration: -3}\n");
        FAIL() << "a negative limit must be rejected";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("shoulder.max_acceleration"), std::string::npos) << e.what();
    }
    EXPECT_THROW(parseJointLimitsYaml("limits: {}"), std::invalid_argument);
    EXPECT_THROW(parseJointLimitsYaml("joint_limits: {a: {max_velocity: fast}}"), std::invalid_argument);
}

TEST(TimingRobotLimits, BuiltinArmAccelerationsCoverSevenJoints)
{
    const JointLimitTable table = builtinArmAccelerationLimits();
    ASSERT_EQ(table.size(), 7u);
    EXPECT_DOUBLE_EQ(table.at("panda_joint2").maxAcceleration, 7.5);
}
