#pragma once

#include <ompl/base/StateValidityChecker.h>

#include "gitstar/planner/problems/BoxWorld.h"
#include "gitstar/planner/robot/RobotModel.h"

namespace gitstar
{
    namespace robot
    {
        /** A point in an R^n hypercube among axis-aligned boxes; state values are its coordinates. FCL is 3-D
            only, so the boxes are checked by the planner library's BoxWorld. */
        class PointRobot : public RobotModel
        {
        public:
            explicit PointRobot(const scene::RobotSpec &spec);

            std::string description() const override;
            unsigned int valueCount() const override;
            ompl::base::SpaceInformationPtr makeSpaceInformation(double resolution) const override;
            void toState(const std::vector<double> &values, const ompl::base::SpaceInformation &si,
                         ompl::base::State *state) const override;

        private:
            std::shared_ptr<const problems::BoxWorld> world_;
        };

        /** Validity checker of a PointRobot: in bounds and in no box (boundaries count as obstacle). Stateless, so
            thread-safe. */
        class PointValidityChecker : public ompl::base::StateValidityChecker
        {
        public:
            PointValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                 std::shared_ptr<const problems::BoxWorld> world);

            bool isValid(const ompl::base::State *state) const override;

        private:
            std::shared_ptr<const problems::BoxWorld> world_;
        };
    }  // namespace robot
}  // namespace gitstar
