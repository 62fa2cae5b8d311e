#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "gitstar/planner/timing/TrapezoidalProfile.h"

using gitstar::timing::TrapezoidalProfile;

TEST(TimingTrapezoidalProfile, ShortDistanceGivesTriangle)
{
    // Reaching 10 would need 100 units of distance at this acceleration; 1 unit peaks at sqrt(1 * 1) = 1.
    const TrapezoidalProfile profile(1.0, 10.0, 1.0);
    EXPECT_DOUBLE_EQ(profile.peakVelocity(), 1.0);
    EXPECT_DOUBLE_EQ(profile.accelerationEnd(), 1.0);
    EXPECT_DOUBLE_EQ(profile.decelerationStart(), 1.0);
    EXPECT_DOUBLE_EQ(profile.duration(), 2.0);
}

TEST(TimingTrapezoidalProfile, LongDistanceCruisesAtTheSpeedBound)
{
    // 1 s to reach speed 1 (0.5 units), 9 s of cruise, 1 s of braking (0.5 units).
    const TrapezoidalProfile profile(10.0, 1.0, 1.0);
    EXPECT_DOUBLE_EQ(profile.peakVelocity(), 1.0);
    EXPECT_DOUBLE_EQ(profile.accelerationEnd(), 1.0);
    EXPECT_DOUBLE_EQ(profile.decelerationStart(), 10.0);
    EXPECT_DOUBLE_EQ(profile.duration(), 11.0);
    EXPECT_DOUBLE_EQ(profile.at(1.0).position, 0.5);
    EXPECT_DOUBLE_EQ(profile.at(5.0).position, 4.5);
    EXPECT_DOUBLE_EQ(profile.at(11.0).position, 10.0);
}

TEST(TimingTrapezoidalProfile, StatesAreConsistentAndWithinBounds)
{
    for (const double distance : {0.01, 0.7, 3.0, 25.0})
    {
        const double vmax = 2.0;
        const double amax = 3.0;
        const TrapezoidalProfile profile(distance, vmax, amax);
        const double h = 1e-6;
        double previous = -1.0;
        for (int i = 0; i <= 1000; ++i)
        {
            const double t = profile.duration() * i / 1000.0;
            const auto s = profile.at(t);
            EXPECT_GE(s.position, previous) << "position must not go backwards at t=" << t;
            previous = s.position;
            EXPECT_LE(s.velocity, vmax * (1 + 1e-12));
            EXPECT_GE(s.velocity, 0.0);
            EXPECT_LE(std::abs(s.acceleration), amax);
            if (t > h && t < profile.duration() - h)
            {
                const double slope = (profile.at(t + h).position - profile.at(t - h).position) / (2 * h);
                EXPECT_NEAR(slope, s.velocity, 1e-4) << "velocity is the derivative of position at t=" << t;
            }
        }
        EXPECT_DOUBLE_EQ(profile.at(profile.duration()).position, distance);
        EXPECT_EQ(profile.at(profile.duration()).velocity, 0.0);
        EXPECT_EQ(profile.at(-1.0).position, 0.0);
    }
}

TEST(TimingTrapezoidalProfile, ZeroDistanceTakesNoTime)
{
    const TrapezoidalProfile profile(0.0, 1.0, 1.0);
    EXPECT_EQ(profile.duration(), 0.0);
    EXPECT_EQ(profile.at(0.0).acceleration, 0.0);
}

TEST(TimingTrapezoidalProfile, RejectsInvalidBounds)
{
    EXPECT_THROW(TrapezoidalProfile(-1.0, 1.0, 1.0), std::invalid_argument);
    EXPECT_THROW(TrapezoidalProfile(1.0, 0.0, 1.0), std::invalid_argument);
    EXPECT_THROW(TrapezoidalProfile(1.0, 1.0, -2.0), std::invalid_argument);
    EXPECT_THROW(TrapezoidalProfile(1.0, std::nan(""), 1.0), std::invalid_argument);
}
