#include "gitstar/planner/robot/PointRobot.h"

#include <stdexcept>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "gitstar/planner/robot/StepMotionValidator.h"

namespace gitstar
{
    namespace robot
    {
        namespace
        {
            std::shared_ptr<const problems::BoxWorld> makeBoxWorld(const scene::RobotSpec &spec)
            {
                if (spec.pointLower.empty() || spec.pointLower.size() != spec.pointUpper.size())
                {
                    throw std::invalid_argument("point robot: lower and upper need one value per dimension");
                }
                auto world = std::make_shared<problems::BoxWorld>(spec.pointLower, spec.pointUpper);
                for (const auto &[lower, upper] : spec.boxes)
                {
                    problems::AlignedBox box;
                    box.lower = lower;
                    box.upper = upper;
                    world->addObstacle(box);
                }
                return world;
            }
        }  // namespace

        PointRobot::PointRobot(const scene::RobotSpec &spec) : world_(makeBoxWorld(spec)) {}

        std::string PointRobot::description() const
        {
            return "point in R^" + std::to_string(world_->dimension());
        }

        unsigned int PointRobot::valueCount() const
        {
            return world_->dimension();
        }

        ompl::base::SpaceInformationPtr PointRobot::makeSpaceInformation(double resolution) const
        {
            const unsigned int n = valueCount();
            auto space = std::make_shared<ompl::base::RealVectorStateSpace>(n);
            ompl::base::RealVectorBounds bounds(n);
            for (unsigned int i = 0; i < n; ++i)
            {
                bounds.setLow(i, world_->lowerBounds()[i]);
                bounds.setHigh(i, world_->upperBounds()[i]);
            }
            space->setBounds(bounds);
            auto si = std::make_shared<ompl::base::SpaceInformation>(space);
            si->setStateValidityChecker(std::make_shared<PointValidityChecker>(si, world_));
            ompl::base::StateSpace *raw = space.get();
            si->setMotionValidator(std::make_shared<StepMotionValidator>(
                si, [raw](const ompl::base::State *a, const ompl::base::State *b) { return raw->distance(a, b); },
                resolution));
            si->setup();
            return si;
        }

        void PointRobot::toState(const std::vector<double> &values, const ompl::base::SpaceInformation &,
                                 ompl::base::State *state) const
        {
            if (values.size() != valueCount())
            {
                throw std::invalid_argument("point state: expected " + std::to_string(valueCount()) + " values, got " +
                                            std::to_string(values.size()));
            }
            auto *point = state->as<ompl::base::RealVectorStateSpace::StateType>();
            for (std::size_t i = 0; i < values.size(); ++i)
            {
                point->values[i] = values[i];
            }
        }

        PointValidityChecker::PointValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                   std::shared_ptr<const problems::BoxWorld> world)
            : ompl::base::StateValidityChecker(si), world_(std::move(world))
        {
        }

        bool PointValidityChecker::isValid(const ompl::base::State *state) const
        {
            return world_->isValid(state->as<ompl::base::RealVectorStateSpace::StateType>()->values);
        }
    }  // namespace robot
}  // namespace gitstar
