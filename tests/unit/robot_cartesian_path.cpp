// followStraightLine: the configurations it returns keep the link on the line with a fixed orientation, are
// spaced as asked, and it refuses lines the arm cannot follow with a message saying why and where.
#include <gtest/gtest.h>

#include <functional>

#include <Eigen/Geometry>

#include "gitstar/planner/robot/BuiltinArm.h"
#include "gitstar/planner/robot/CartesianPath.h"

namespace
{
    using namespace gitstar;

    robot::KinematicChainPtr arm()
    {
        return robot::KinematicChain::fromUrdf(robot::builtinArmUrdf());
    }

    // A comfortable pose of the arm: elbow bent, hand in front of the base pointing down.
    const std::vector<double> kReady{0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.785};

    Eigen::Isometry3d linkPose(const robot::KinematicChain &chain, const std::vector<double> &q, std::size_t link)
    {
        std::vector<Eigen::Isometry3d> frames(chain.links().size());
        chain.forwardKinematics(q.data(), frames.data());
        return frames[link];
    }

    std::string messageOf(const std::function<void()> &call)
    {
        try
        {
            call();
        }
        catch (const std::invalid_argument &error)
        {
            return error.what();
        }
        return "(no exception)";
    }

    TEST(FollowStraightLine, KeepsTheLinkOnTheLineWithItsOrientation)
    {
        const auto chain = arm();
        const auto tcp = static_cast<std::size_t>(chain->linkIndex("panda_tcp"));
        const Eigen::Vector3d displacement(0.03, -0.05, 0.04);
        const auto line = robot::followStraightLine(*chain, kReady, tcp, displacement);

        const Eigen::Isometry3d start = linkPose(*chain, kReady, tcp);
        ASSERT_GE(line.size(), 3u);
        EXPECT_EQ(line.front(), kReady);
        double previousAlong = 0.0;
        for (std::size_t i = 1; i < line.size(); ++i)
        {
            const Eigen::Isometry3d pose = linkPose(*chain, line[i], tcp);
            const Eigen::Vector3d offset = pose.translation() - start.translation();
            const double along = offset.dot(displacement.normalized());
            EXPECT_LT((offset - along * displacement.normalized()).norm(), 1e-5) << "waypoint " << i;
            EXPECT_LT(Eigen::AngleAxisd(pose.linear() * start.linear().transpose()).angle(), 1e-5) << i;
            EXPECT_GT(along, previousAlong) << i;
            EXPECT_LE(along - previousAlong, 0.005 + 1e-6) << i;
            previousAlong = along;
        }
        EXPECT_NEAR(previousAlong, displacement.norm(), 1e-5);
    }

    TEST(FollowStraightLine, ConfigurationsChangeContinuously)
    {
        const auto chain = arm();
        const auto tcp = static_cast<std::size_t>(chain->linkIndex("panda_tcp"));
        const auto line = robot::followStraightLine(*chain, kReady, tcp, Eigen::Vector3d(0.1, 0.0, 0.0));
        for (std::size_t i = 1; i < line.size(); ++i)
        {
            double change = 0.0;
            for (std::size_t j = 0; j < line[i].size(); ++j)
            {
                change = std::max(change, std::abs(line[i][j] - line[i - 1][j]));
            }
            // 5 mm of hand travel at about 0.5 m from the shoulder needs only hundredths of a radian.
            EXPECT_LT(change, 0.05) << "waypoint " << i;
        }
    }

    TEST(FollowStraightLine, RefusesALineOutOfReach)
    {
        const auto chain = arm();
        const auto tcp = static_cast<std::size_t>(chain->linkIndex("panda_tcp"));
        const std::string message =
            messageOf([&] { robot::followStraightLine(*chain, kReady, tcp, Eigen::Vector3d(0.0, 0.0, 0.9)); });
        // Straight up by 0.9 m stretches the arm to its singularity or past a joint limit, whichever comes first.
        EXPECT_TRUE(message.find("singularity") != std::string::npos ||
                    message.find("leaves its limits") != std::string::npos)
            << message;
        EXPECT_NE(message.find("mm along the line"), std::string::npos) << message;
    }

    TEST(FollowStraightLine, NamesTheJointThatLeavesItsLimits)
    {
        const auto chain = arm();
        const auto tcp = static_cast<std::size_t>(chain->linkIndex("panda_tcp"));
        std::vector<double> nearLimit = kReady;
        nearLimit[0] = chain->upperBounds()[0] - 1e-4;
        // Moving the hand around the base's vertical axis, the way the first joint turns, needs that joint.
        const Eigen::Vector3d position = linkPose(*chain, nearLimit, tcp).translation();
        const Eigen::Vector3d around = Eigen::Vector3d::UnitZ().cross(position).normalized();
        const std::string message =
            messageOf([&] { robot::followStraightLine(*chain, nearLimit, tcp, 0.05 * around); });
        EXPECT_NE(message.find("joint 'panda_joint1' leaves its limits"), std::string::npos) << message;
    }

    TEST(FollowStraightLine, RefusesBadArguments)
    {
        const auto chain = arm();
        const auto tcp = static_cast<std::size_t>(chain->linkIndex("panda_tcp"));
        EXPECT_NE(messageOf(
                      [&] {
                          robot::followStraightLine(*chain, {0.0, 0.0}, tcp, Eigen::Vector3d::UnitX());
                      })
                      .find("7 joints"),
                  std::string::npos);
        EXPECT_NE(messageOf([&] { robot::followStraightLine(*chain, kReady, tcp, Eigen::Vector3d::Zero()); })
                      .find("non-zero length"),
                  std::string::npos);
        const auto base = static_cast<std::size_t>(chain->linkIndex("panda_link0"));
        EXPECT_NE(messageOf([&] { robot::followStraightLine(*chain, kReady, base, Eigen::Vector3d::UnitX()); })
                      .find("not moved by any joint"),
                  std::string::npos);
    }
}  // namespace
