#include "gitstar/planner/timing/StopAtWaypointsParameterization.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "gitstar/planner/timing/TrapezoidalProfile.h"

namespace gitstar
{
    namespace timing
    {
        namespace
        {
            void validateWaypoints(const std::vector<std::vector<double>> &waypoints, std::size_t dof)
            {
                for (std::size_t i = 0; i < waypoints.size(); ++i)
                {
                    if (waypoints[i].size() != dof)
                    {
                        throw std::invalid_argument("waypoints[" + std::to_string(i) + "] has " +
                                                    std::to_string(waypoints[i].size()) + " values, expected " +
                                                    std::to_string(dof));
                    }
                    for (std::size_t j = 0; j < dof; ++j)
                    {
                        if (!std::isfinite(waypoints[i][j]))
                        {
                            throw std::invalid_argument("waypoints[" + std::to_string(i) + "][" + std::to_string(j) +
                                                        "] is not finite");
                        }
                    }
                }
            }

            /** Waypoints this close in every joint would give a segment so short that adding its duration to
                the elapsed time could round away, breaking strictly increasing times. */
            constexpr double kMergeTolerance = 1e-12;

            bool almostEqual(const std::vector<double> &a, const std::vector<double> &b)
            {
                for (std::size_t j = 0; j < a.size(); ++j)
                {
                    if (std::abs(a[j] - b[j]) > kMergeTolerance)
                    {
                        return false;
                    }
                }
                return true;
            }

            /** One straight segment between two distinct waypoints, timed by a profile of the path parameter
                s in [0, 1]. */
            struct Segment
            {
                Eigen::VectorXd start;
                Eigen::VectorXd delta;
                TrapezoidalProfile profile;
            };

            Segment makeSegment(const std::vector<double> &from, const std::vector<double> &to,
                                const JointLimits &limits)
            {
                const auto dof = static_cast<Eigen::Index>(from.size());
                const Eigen::Map<const Eigen::VectorXd> a(from.data(), dof);
                const Eigen::Map<const Eigen::VectorXd> b(to.data(), dof);
                Eigen::VectorXd delta = b - a;

                // The tightest joint bounds the speed and acceleration of the shared path parameter.
                double sVelocity = std::numeric_limits<double>::infinity();
                double sAcceleration = std::numeric_limits<double>::infinity();
                for (Eigen::Index j = 0; j < dof; ++j)
                {
                    const double distance = std::abs(delta[j]);
                    if (distance > 0.0)
                    {
                        const auto k = static_cast<std::size_t>(j);
                        sVelocity = std::min(sVelocity, limits.maxVelocity[k] / distance);
                        sAcceleration = std::min(sAcceleration, limits.maxAcceleration[k] / distance);
                    }
                }
                return Segment{a, std::move(delta), TrapezoidalProfile(1.0, sVelocity, sAcceleration)};
            }

            /** Times of the points inside (0, duration] of one segment: every phase boundary, plus evenly spread
                times so that no gap exceeds maxPeriod. */
            std::vector<double> sampleTimes(const TrapezoidalProfile &profile, double maxPeriod)
            {
                std::vector<double> boundaries{0.0, profile.accelerationEnd()};
                // A cruise this short is a rounding artefact of a triangular profile, not a phase of its own.
                if (profile.decelerationStart() - profile.accelerationEnd() > 1e-9)
                {
                    boundaries.push_back(profile.decelerationStart());
                }
                boundaries.push_back(profile.duration());

                std::vector<double> times;
                for (std::size_t k = 0; k + 1 < boundaries.size(); ++k)
                {
                    const double begin = boundaries[k];
                    const double length = boundaries[k + 1] - begin;
                    if (length <= 0.0)
                    {
                        continue;
                    }
                    const auto pieces = static_cast<std::size_t>(std::max(1.0, std::ceil(length / maxPeriod)));
                    for (std::size_t i = 1; i <= pieces; ++i)
                    {
                        times.push_back(i == pieces
                                            ? boundaries[k + 1]
                                            : begin + length * static_cast<double>(i) / static_cast<double>(pieces));
                    }
                }
                return times;
            }
        }  // namespace

        StopAtWaypointsParameterization::StopAtWaypointsParameterization(SamplingOptions options) : options_(options)
        {
            if (!(options_.maxSamplePeriod > 0.0) || !std::isfinite(options_.maxSamplePeriod))
            {
                throw std::invalid_argument("max_sample_period must be finite and positive");
            }
        }

        TimedTrajectory StopAtWaypointsParameterization::compute(const std::vector<std::vector<double>> &waypoints,
                                                                 const JointLimits &limits,
                                                                 const ScalingFactors &scaling) const
        {
            const std::size_t dof = limits.maxVelocity.size();
            validateLimits(limits, dof);
            validateScaling(scaling);
            validateWaypoints(waypoints, dof);
            const JointLimits scaled = scaledLimits(limits, scaling);

            // Build every segment first so that the output can be sized once.
            std::vector<Segment> segments;
            std::vector<std::vector<double>> segmentTimes;
            std::size_t pointCount = waypoints.empty() ? 0 : 1;
            std::size_t lastKept = 0;
            for (std::size_t i = 1; i < waypoints.size(); ++i)
            {
                if (almostEqual(waypoints[lastKept], waypoints[i]))
                {
                    continue;
                }
                segments.push_back(makeSegment(waypoints[lastKept], waypoints[i], scaled));
                segmentTimes.push_back(sampleTimes(segments.back().profile, options_.maxSamplePeriod));
                pointCount += segmentTimes.back().size();
                lastKept = i;
            }

            TimedTrajectory trajectory;
            const auto rows = static_cast<Eigen::Index>(dof);
            const auto cols = static_cast<Eigen::Index>(pointCount);
            trajectory.positions.resize(rows, cols);
            trajectory.velocities.setZero(rows, cols);
            trajectory.accelerations.setZero(rows, cols);
            trajectory.timeFromStart.reserve(pointCount);
            if (pointCount == 0)
            {
                return trajectory;
            }

            // Every waypoint is a point at rest; the robot stops there.
            trajectory.positions.col(0) = Eigen::Map<const Eigen::VectorXd>(waypoints.front().data(), rows);
            trajectory.timeFromStart.push_back(0.0);
            Eigen::Index column = 1;
            double segmentStart = 0.0;
            for (std::size_t s = 0; s < segments.size(); ++s)
            {
                const Segment &segment = segments[s];
                const std::vector<double> &times = segmentTimes[s];
                for (std::size_t k = 0; k < times.size(); ++k, ++column)
                {
                    const bool isWaypoint = k + 1 == times.size();
                    if (isWaypoint)
                    {
                        trajectory.positions.col(column) = segment.start + segment.delta;
                    }
                    else
                    {
                        const TrapezoidalProfile::Sample p = segment.profile.at(times[k]);
                        trajectory.positions.col(column) = segment.start + p.position * segment.delta;
                        trajectory.velocities.col(column) = p.velocity * segment.delta;
                        trajectory.accelerations.col(column) = p.acceleration * segment.delta;
                    }
                    trajectory.timeFromStart.push_back(segmentStart + times[k]);
                }
                segmentStart += segment.profile.duration();
            }
            return trajectory;
        }
    }  // namespace timing
}  // namespace gitstar
