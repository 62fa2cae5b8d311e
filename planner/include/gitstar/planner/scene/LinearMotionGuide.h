#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "gitstar/planner/informed/SamplingGuide.h"
#include "gitstar/planner/robot/RobotModel.h"
#include "gitstar/planner/scene/SceneFile.h"

namespace gitstar
{
    namespace scene
    {
        /** Why a LinearMotionSpec gave no guide path, so that callers can answer each case differently (a service
            refuses a bad link at once, but reports a colliding line as a planning outcome). */
        class LinearMotionError : public std::invalid_argument
        {
        public:
            enum class Reason
            {
                /** The robot is not a chain, or has no link of that name. */
                NoSuchLink,
                /** The link cannot follow the line: a joint limit, a singularity or a jump of the solution. */
                Unfollowable,
                /** A configuration along the line, or a motion between two of them, is in collision. */
                Collides
            };

            LinearMotionError(Reason reason, const std::string &message)
                : std::invalid_argument(message), reason_(reason)
            {
            }

            Reason reason() const { return reason_; }

        private:
            Reason reason_;
        };

        /** The waypoints of one straight-line move of a chain robot's link next to `root` (a start for a
            GuideAnchor::Start retreat, a goal for a GuideAnchor::Goal approach), in the order away from the root.
            The whole line is checked every 5 mm (each configuration valid, each motion between neighbours valid in
            si); at most 8 of those configurations, evenly spread and ending at the line's end, are kept, so that
            a planner's nearest neighbours of the far end still reach beyond the line. An approach arrives at the
            goal along spec.direction, so its waypoints lie behind the goal. spec.direction need not be a unit
            vector; spec.distance is in metres.
            Throws LinearMotionError whose message starts with `field` (e.g. "goals[0].approach: the robot
            collides within 5 mm of the goal along the line"). */
        informed::GuidePath linearMotionGuidePath(const LinearMotionSpec &spec, const std::string &field,
                                                  informed::GuideAnchor anchor, const std::vector<double> &root,
                                                  const robot::RobotModel &robot,
                                                  const ompl::base::SpaceInformation &si);
    }  // namespace scene
}  // namespace gitstar
