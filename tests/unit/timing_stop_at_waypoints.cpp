#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "gitstar/planner/timing/StopAtWaypointsParameterization.h"

using gitstar::timing::JointLimits;
using gitstar::timing::SamplingOptions;
using gitstar::timing::ScalingFactors;
using gitstar::timing::StopAtWaypointsParameterization;
using gitstar::timing::TimedTrajectory;

namespace
{
    const std::vector<std::vector<double>> kPath{{0.0, 0.0, 0.0}, {1.0, -0.5, 0.2}, {1.0, 0.5, 2.0}, {-1.0, 0.5, 2.0}};
    const JointLimits kLimits{{1.0, 0.5, 2.0}, {2.0, 1.0, 4.0}};

    /** Checks the properties a controller relies on and returns the largest velocity ratio (|dq|/dt over the
        limit) seen between consecutive points. */
    double checkTrajectory(const TimedTrajectory &trajectory, const JointLimits &limits, double velocityScale)
    {
        double worst = 0.0;
        for (std::size_t i = 1; i < trajectory.size(); ++i)
        {
            const double dt = trajectory.timeFromStart[i] - trajectory.timeFromStart[i - 1];
            EXPECT_GT(dt, 0.0) << "time_from_start must strictly increase at point " << i;
            for (std::size_t j = 0; j < trajectory.dof(); ++j)
            {
                const auto r = static_cast<Eigen::Index>(j);
                const auto c = static_cast<Eigen::Index>(i);
                const double average = std::abs(trajectory.positions(r, c) - trajectory.positions(r, c - 1)) / dt;
                const double limit = limits.maxVelocity[j] * velocityScale;
                EXPECT_LE(average, limit * (1 + 1e-9)) << "joint " << j << " between points " << i - 1 << "/" << i;
                EXPECT_LE(std::abs(trajectory.velocities(r, c)), limit * (1 + 1e-9));
                worst = std::max(worst, average / limit);
            }
        }
        return worst;
    }
}  // namespace

TEST(TimingStopAtWaypoints, RespectsLimitsAndIncreasesTime)
{
    const StopAtWaypointsParameterization timing(SamplingOptions{0.05});
    const TimedTrajectory trajectory = timing.compute(kPath, kLimits);
    ASSERT_GT(trajectory.size(), kPath.size());
    EXPECT_EQ(trajectory.dof(), 3u);
    EXPECT_EQ(trajectory.timeFromStart.front(), 0.0);
    const double worst = checkTrajectory(trajectory, kLimits, 1.0);
    // With fine sampling some joint cruises at (nearly) its limit: the profile is not needlessly slow.
    EXPECT_GT(worst, 0.9);
    for (Eigen::Index c = 0; c < trajectory.accelerations.cols(); ++c)
    {
        for (Eigen::Index r = 0; r < 3; ++r)
        {
            EXPECT_LE(std::abs(trajectory.accelerations(r, c)), kLimits.maxAcceleration[r] * (1 + 1e-9));
        }
    }
}

TEST(TimingStopAtWaypoints, StopsExactlyAtEveryWaypoint)
{
    const StopAtWaypointsParameterization timing;
    const TimedTrajectory trajectory = timing.compute(kPath, kLimits);
    std::size_t found = 0;
    for (Eigen::Index c = 0; c < trajectory.positions.cols(); ++c)
    {
        const Eigen::VectorXd expected = Eigen::Map<const Eigen::VectorXd>(kPath[found].data(), 3);
        if (trajectory.positions.col(c) == expected)
        {
            EXPECT_EQ(trajectory.velocities.col(c).norm(), 0.0) << "the robot rests at waypoint " << found;
            ++found;
            if (found == kPath.size())
            {
                EXPECT_EQ(c, trajectory.positions.cols() - 1) << "the last waypoint is the last point";
                break;
            }
        }
    }
    EXPECT_EQ(found, kPath.size());
}

TEST(TimingStopAtWaypoints, StaysOnTheStraightSegment)
{
    // The planner checked the straight line; every sample must lie on it.
    const std::vector<std::vector<double>> path{{0.0, 0.0}, {2.0, 0.5}};
    const JointLimits limits{{1.0, 1.0}, {1.0, 1.0}};
    const TimedTrajectory trajectory = StopAtWaypointsParameterization(SamplingOptions{0.01}).compute(path, limits);
    for (Eigen::Index c = 0; c < trajectory.positions.cols(); ++c)
    {
        EXPECT_NEAR(trajectory.positions(1, c), 0.25 * trajectory.positions(0, c), 1e-12);
        EXPECT_NEAR(trajectory.velocities(1, c), 0.25 * trajectory.velocities(0, c), 1e-12);
    }
}

TEST(TimingStopAtWaypoints, SingleJointMatchesTheAnalyticDuration)
{
    // Distance 10 at v = 1, a = 1: 1 s up, 9 s cruise, 1 s down.
    const TimedTrajectory trajectory =
        StopAtWaypointsParameterization().compute({{0.0}, {10.0}}, JointLimits{{1.0}, {1.0}});
    EXPECT_NEAR(trajectory.duration(), 11.0, 1e-12);
}

TEST(TimingStopAtWaypoints, ScalingSlowsTheMotionDown)
{
    const std::vector<std::vector<double>> path{{0.0}, {10.0}};
    const JointLimits limits{{1.0}, {1.0}};
    const StopAtWaypointsParameterization timing;
    const double full = timing.compute(path, limits).duration();
    const TimedTrajectory half = timing.compute(path, limits, ScalingFactors{0.5, 1.0});
    // 0.5 s up and 0.5 s down cover 0.25; the remaining 9.75 take 19.5 s at speed 0.5.
    EXPECT_NEAR(half.duration(), 20.5, 1e-9);
    EXPECT_GT(half.duration(), full);
    checkTrajectory(half, limits, 0.5);
    const TimedTrajectory gentle = timing.compute(path, limits, ScalingFactors{1.0, 0.25});
    EXPECT_GT(gentle.duration(), full);
    EXPECT_LE(gentle.accelerations.cwiseAbs().maxCoeff(), 0.25);
}

TEST(TimingStopAtWaypoints, SamplePeriodBoundsTheGaps)
{
    const TimedTrajectory trajectory = StopAtWaypointsParameterization(SamplingOptions{0.2}).compute(kPath, kLimits);
    for (std::size_t i = 1; i < trajectory.size(); ++i)
    {
        EXPECT_LE(trajectory.timeFromStart[i] - trajectory.timeFromStart[i - 1], 0.2 + 1e-12);
    }
}

TEST(TimingStopAtWaypoints, MergesDuplicateWaypoints)
{
    const std::vector<std::vector<double>> path{{0.0}, {0.0}, {1.0}, {1.0}, {1.0}};
    const TimedTrajectory trajectory = StopAtWaypointsParameterization().compute(path, JointLimits{{1.0}, {1.0}});
    checkTrajectory(trajectory, JointLimits{{1.0}, {1.0}}, 1.0);
    EXPECT_NEAR(trajectory.duration(), 2.0, 1e-12);
    EXPECT_EQ(trajectory.positions(0, trajectory.positions.cols() - 1), 1.0);
}

TEST(TimingStopAtWaypoints, DegenerateInputs)
{
    const StopAtWaypointsParameterization timing;
    EXPECT_EQ(timing.compute({}, kLimits).size(), 0u);
    const TimedTrajectory single = timing.compute({{1.0, 2.0, 3.0}}, kLimits);
    ASSERT_EQ(single.size(), 1u);
    EXPECT_EQ(single.timeFromStart[0], 0.0);
    EXPECT_EQ(single.positions(2, 0), 3.0);
}

namespace
{
    /** Expects compute() to throw std::invalid_argument whose message contains field. */
    void expectRejected(const std::vector<std::vector<double>> &path, const JointLimits &limits,
                        const ScalingFactors &scaling, const std::string &field)
    {
        try
        {
            StopAtWaypointsParameterization().compute(path, limits, scaling);
            ADD_FAILURE() << "expected a rejection naming " << field;
        }
        catch (const std::invalid_argument &e)
        {
            EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
        }
    }
}  // namespace

TEST(TimingStopAtWaypoints, RejectsBadInputNamingTheField)
{
    expectRejected({{0, 0, 0}, {1, 1}}, kLimits, {}, "waypoints[1]");
    expectRejected({{0, 0, 0}, {1, std::nan(""), 1}}, kLimits, {}, "waypoints[1][1]");
    expectRejected(kPath, JointLimits{{1.0, -1.0, 1.0}, {1, 1, 1}}, {}, "max_velocity[1]");
    expectRejected(kPath, JointLimits{{1.0, 1.0, 1.0}, {1, 1}}, {}, "max_acceleration");
    expectRejected(kPath, kLimits, ScalingFactors{0.0, 1.0}, "velocity_scaling");
    expectRejected(kPath, kLimits, ScalingFactors{1.0, 1.5}, "acceleration_scaling");
    expectRejected(kPath, kLimits, ScalingFactors{std::nan(""), 1.0}, "velocity_scaling");
    EXPECT_THROW(StopAtWaypointsParameterization(SamplingOptions{0.0}), std::invalid_argument);
}
