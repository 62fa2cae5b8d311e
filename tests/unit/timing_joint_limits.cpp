#include <gtest/gtest.h>

#include <stdexcept>

#include "gitstar/planner/timing/JointLimits.h"

using gitstar::timing::JointLimits;
using gitstar::timing::limitsForJoints;
using gitstar::timing::NamedJointLimit;
using gitstar::timing::scaledLimits;
using gitstar::timing::ScalingFactors;

TEST(TimingJointLimits, ScalingMultipliesEveryJoint)
{
    const JointLimits scaled = scaledLimits(JointLimits{{2.0, 4.0}, {1.0, 3.0}}, ScalingFactors{0.5, 0.1});
    EXPECT_DOUBLE_EQ(scaled.maxVelocity[0], 1.0);
    EXPECT_DOUBLE_EQ(scaled.maxVelocity[1], 2.0);
    EXPECT_DOUBLE_EQ(scaled.maxAcceleration[0], 0.1);
    EXPECT_DOUBLE_EQ(scaled.maxAcceleration[1], 0.3);
}

TEST(TimingJointLimits, OverridesReplaceOnlyTheFieldsTheySet)
{
    // URDF gives velocities only; a deployment adds accelerations and tightens one velocity.
    const std::map<std::string, NamedJointLimit> urdf{{"j1", {2.0, 0.0}}, {"j2", {3.0, 0.0}}};
    const std::map<std::string, NamedJointLimit> overrides{{"j1", {0.0, 5.0}}, {"j2", {1.5, 6.0}}};
    const JointLimits limits = limitsForJoints({"j2", "j1"}, urdf, overrides);
    ASSERT_EQ(limits.maxVelocity.size(), 2u);
    EXPECT_DOUBLE_EQ(limits.maxVelocity[0], 1.5);
    EXPECT_DOUBLE_EQ(limits.maxAcceleration[0], 6.0);
    EXPECT_DOUBLE_EQ(limits.maxVelocity[1], 2.0);
    EXPECT_DOUBLE_EQ(limits.maxAcceleration[1], 5.0);
}

TEST(TimingJointLimits, MissingLimitNamesTheJoint)
{
    const std::map<std::string, NamedJointLimit> urdf{{"j1", {2.0, 0.0}}};
    try
    {
        limitsForJoints({"j1"}, urdf);
        FAIL() << "a joint without acceleration limit must be rejected";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("'j1'"), std::string::npos) << e.what();
    }
    EXPECT_THROW(limitsForJoints({"unknown"}, urdf), std::invalid_argument);
}
