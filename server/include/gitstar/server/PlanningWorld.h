#pragma once

#include <memory>
#include <string>
#include <vector>

#include <ompl/geometric/SimpleSetup.h>

#include "gitstar/planner/problems/Problem.h"
#include "gitstar/planner/robot/ChainRobot.h"
#include "gitstar/server/SceneGeometry.h"
#include "gitstar/v1/planning.pb.h"

namespace gitstar
{
    namespace server
    {
        /** Everything a worker needs to build its own SpaceInformation for a request: a robot in a world. It is
            immutable and shared; each worker calls makeSetup() once and keeps the result for as long as
            requests keep naming the same key(). */
        class PlanningWorld
        {
        public:
            virtual ~PlanningWorld() = default;

            /** Identity of the (world, robot) pair: equal keys give interchangeable setups. */
            virtual const std::string &key() const = 0;

            /** A short name for logs, e.g. "DW-R4" or "scene:1a2b3c4d". */
            virtual const std::string &label() const = 0;

            /** Names of the configuration's coordinates, in state order. */
            virtual const std::vector<std::string> &jointNames() const = 0;

            /** A fresh setup with its own space, validity checker and, if the world has one, its own query. */
            virtual ompl::geometric::SimpleSetupPtr makeSetup() const = 0;

            /** True if makeSetup() comes with a start and a goal of its own. */
            virtual bool hasDefaultQuery() const = 0;

            /** The robot, when it is a kinematic chain whose links can move along a line (goal approaches, start
                retreats); null for point robots and the hypercube problems, which have no links. Its toState()
                fills the states of makeSetup()'s space. */
            virtual std::shared_ptr<const robot::ChainRobot> chainRobot() const { return nullptr; }
        };

        using PlanningWorldPtr = std::shared_ptr<const PlanningWorld>;

        /** A built-in benchmark problem (or built-in robot scene) as a world. */
        PlanningWorldPtr makeProblemWorld(problems::ProblemPtr problem, const std::string &key);

        /** A point robot of the request's dimension and radius in a cached scene. */
        PlanningWorldPtr makePointRobotWorld(SceneGeometryPtr scene, const v1::PointRobot &robot);
    }  // namespace server
}  // namespace gitstar
