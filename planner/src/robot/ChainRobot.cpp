#include "gitstar/planner/robot/ChainRobot.h"

#include <stdexcept>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "gitstar/planner/robot/ChainValidityChecker.h"
#include "gitstar/planner/robot/StepMotionValidator.h"

namespace gitstar
{
    namespace robot
    {
        ChainRobot::ChainRobot(KinematicChainPtr chain, scene::FclGeometryPtr geometry, bool selfCollision)
            : chain_(std::move(chain)), geometry_(std::move(geometry)), selfCollision_(selfCollision)
        {
            if (chain_->variableCount() == 0)
            {
                throw std::invalid_argument("chain: the URDF has no movable joints");
            }
        }

        std::string ChainRobot::description() const
        {
            return "chain with " + std::to_string(chain_->variableCount()) + " joints, " +
                   std::to_string(chain_->shapes().size()) + " collision shapes";
        }

        unsigned int ChainRobot::valueCount() const
        {
            return static_cast<unsigned int>(chain_->variableCount());
        }

        ompl::base::SpaceInformationPtr ChainRobot::makeSpaceInformation(double resolution) const
        {
            const unsigned int n = valueCount();
            auto space = std::make_shared<ompl::base::RealVectorStateSpace>(n);
            ompl::base::RealVectorBounds bounds(n);
            for (unsigned int i = 0; i < n; ++i)
            {
                bounds.setLow(i, chain_->lowerBounds()[i]);
                bounds.setHigh(i, chain_->upperBounds()[i]);
                space->setDimensionName(i, chain_->variableNames()[i]);
            }
            space->setBounds(bounds);
            auto si = std::make_shared<ompl::base::SpaceInformation>(space);
            si->setStateValidityChecker(std::make_shared<ChainValidityChecker>(si, chain_, geometry_, selfCollision_));
            KinematicChainPtr chain = chain_;
            si->setMotionValidator(std::make_shared<StepMotionValidator>(
                si,
                [chain](const ompl::base::State *a, const ompl::base::State *b)
                {
                    return chain->displacementBound(a->as<ompl::base::RealVectorStateSpace::StateType>()->values,
                                                    b->as<ompl::base::RealVectorStateSpace::StateType>()->values);
                },
                resolution));
            si->setup();
            return si;
        }

        void ChainRobot::toState(const std::vector<double> &values, const ompl::base::SpaceInformation &,
                                 ompl::base::State *state) const
        {
            if (values.size() != valueCount())
            {
                throw std::invalid_argument("chain state: expected " + std::to_string(valueCount()) +
                                            " joint values, got " + std::to_string(values.size()));
            }
            auto *joints = state->as<ompl::base::RealVectorStateSpace::StateType>();
            for (std::size_t i = 0; i < values.size(); ++i)
            {
                joints->values[i] = values[i];
            }
        }
    }  // namespace robot
}  // namespace gitstar
