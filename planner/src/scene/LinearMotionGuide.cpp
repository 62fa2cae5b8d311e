#include "gitstar/planner/scene/LinearMotionGuide.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <ompl/base/ScopedState.h>

#include "gitstar/planner/robot/CartesianPath.h"
#include "gitstar/planner/robot/ChainRobot.h"

namespace gitstar
{
    namespace scene
    {
        namespace
        {
            constexpr std::size_t kMaxGuideWaypoints = 8u;

            std::string millimetres(double metres)
            {
                std::ostringstream out;
                out.precision(3);
                out << metres * 1000.0 << " mm";
                return out.str();
            }
        }  // namespace

        informed::GuidePath linearMotionGuidePath(const LinearMotionSpec &spec, const std::string &field,
                                                  informed::GuideAnchor anchor, const std::vector<double> &root,
                                                  const robot::RobotModel &robot,
                                                  const ompl::base::SpaceInformation &si)
        {
            using Reason = LinearMotionError::Reason;
            const auto *chainRobot = dynamic_cast<const robot::ChainRobot *>(&robot);
            if (chainRobot == nullptr)
            {
                throw LinearMotionError(Reason::NoSuchLink,
                                        field + ": only a chain robot has links to move along a line");
            }
            const robot::KinematicChain &chain = *chainRobot->chain();
            const int link = chain.linkIndex(spec.link);
            if (link < 0)
            {
                std::string names;
                for (const auto &candidate : chain.links())
                {
                    names += (names.empty() ? "" : ", ") + candidate.name;
                }
                throw LinearMotionError(Reason::NoSuchLink, field + ".link: the robot has no link '" + spec.link +
                                                                "' (it has " + names + ")");
            }
            const double length = spec.direction.norm();
            if (!(length > 0.0) || !std::isfinite(length))
            {
                throw LinearMotionError(Reason::Unfollowable, field + ".direction: must be finite and not zero");
            }
            Eigen::Vector3d direction = spec.direction / length;
            if (spec.inLinkFrame)
            {
                std::vector<Eigen::Isometry3d> frames(chain.links().size());
                chain.forwardKinematics(root.data(), frames.data());
                direction = frames[static_cast<std::size_t>(link)].linear() * direction;
            }
            const double sign = anchor == informed::GuideAnchor::Goal ? -1.0 : 1.0;
            const robot::StraightLineOptions options;
            std::vector<std::vector<double>> line;
            try
            {
                line = robot::followStraightLine(chain, root, static_cast<std::size_t>(link),
                                                 sign * spec.distance * direction, options);
            }
            catch (const std::invalid_argument &error)
            {
                throw LinearMotionError(Reason::Unfollowable, field + ": " + error.what());
            }
            const std::string rootName = anchor == informed::GuideAnchor::Goal ? "goal" : "start";
            ompl::base::ScopedState<> previous(si.getStateSpace()), current(si.getStateSpace());
            robot.toState(line.front(), si, previous.get());
            informed::GuidePath path{anchor, {}};
            for (std::size_t i = 1; i < line.size(); ++i)
            {
                robot.toState(line[i], si, current.get());
                const double travelled = std::min(spec.distance, static_cast<double>(i) * options.waypointSpacing);
                if (!si.isValid(current.get()) || !si.checkMotion(previous.get(), current.get()))
                {
                    throw LinearMotionError(Reason::Collides, field + ": the robot collides within " +
                                                                  millimetres(travelled) + " of the " + rootName +
                                                                  " along the line");
                }
                si.copyState(previous.get(), current.get());
            }
            // Planners connect a sample to its 20-35 nearest neighbours: a chain denser than that would have only
            // itself as the far end's neighbours, cut off from the free space the line leads to (ABIT* solved
            // 0 of 1 kitchen runs with 40 waypoints). Keep at most kMaxGuideWaypoints, evenly spread, with the end.
            const std::size_t checked = line.size() - 1;
            const std::size_t kept = std::min(checked, kMaxGuideWaypoints);
            for (std::size_t j = 1; j <= kept; ++j)
            {
                path.waypoints.push_back(line[(j * checked + kept - 1) / kept]);
            }
            return path;
        }
    }  // namespace scene
}  // namespace gitstar
