#pragma once

#include "gitstar/planner/robot/KinematicChain.h"
#include "gitstar/planner/robot/RobotModel.h"

namespace gitstar
{
    namespace robot
    {
        /** A URDF kinematic chain among scene obstacles: joint space with the URDF's bounds, FCL checking with
            self-collision, and motion steps bounded by the chain's per-joint reach. */
        class ChainRobot : public RobotModel
        {
        public:
            ChainRobot(KinematicChainPtr chain, scene::FclGeometryPtr geometry, bool selfCollision);

            std::string description() const override;
            unsigned int valueCount() const override;
            ompl::base::SpaceInformationPtr makeSpaceInformation(double resolution) const override;
            void toState(const std::vector<double> &values, const ompl::base::SpaceInformation &si,
                         ompl::base::State *state) const override;

            const KinematicChainPtr &chain() const { return chain_; }

        private:
            KinematicChainPtr chain_;
            scene::FclGeometryPtr geometry_;
            bool selfCollision_;
        };
    }  // namespace robot
}  // namespace gitstar
