// Our planners check edges themselves. With a motion validator that states its own resolution (a robot's
// StepMotionValidator), they must check at that resolution, not at the state space's default one: a wall thinner
// than the space's longest valid segment but thicker than the validator's step must not be stepped over. The
// wall's corner also catches an edge whose sparse checks (reverse search) and full check (forward search) count
// positions from opposite ends.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "gitstar/planner/EITstar.h"
#include "gitstar/planner/GITstar.h"
#include "gitstar/planner/robot/StepMotionValidator.h"

namespace
{
    constexpr double kWallLow = 0.5;
    constexpr double kWallHigh = 0.504;  // 4 mm: a third of the space's default segment (1 % of the extent)
    constexpr double kGapLow = 0.9;      // the wall leaves a gap at the top
    constexpr double kStep = 0.001;      // the validator's resolution

    bool insideWall(const double *x)
    {
        return x[0] >= kWallLow && x[0] <= kWallHigh && x[1] < kGapLow;
    }

    ompl::geometric::SimpleSetupPtr makeThinWallSetup()
    {
        auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2u);
        space->setBounds(0.0, 1.0);
        auto setup = std::make_shared<ompl::geometric::SimpleSetup>(space);
        const ompl::base::SpaceInformationPtr si = setup->getSpaceInformation();
        setup->setStateValidityChecker(
            [](const ompl::base::State *state)
            { return !insideWall(state->as<ompl::base::RealVectorStateSpace::StateType>()->values); });
        si->setMotionValidator(std::make_shared<gitstar::robot::StepMotionValidator>(
            si, [si](const ompl::base::State *a, const ompl::base::State *b) { return si->distance(a, b); }, kStep));
        ompl::base::ScopedState<> start(space), goal(space);
        start[0] = 0.2;
        start[1] = 0.2;
        goal[0] = 0.8;
        goal[1] = 0.2;
        setup->setStartAndGoalStates(start, goal);
        setup->setup();
        return setup;
    }

    template <typename Planner>
    void expectPathGoesAroundTheWall()
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        const auto setup = makeThinWallSetup();
        // The space's own segment would step over the wall; the premise of the test.
        const ompl::base::SpaceInformationPtr &si = setup->getSpaceInformation();
        ASSERT_GT(si->getStateSpace()->getLongestValidSegmentLength(), 2.0 * (kWallHigh - kWallLow));
        setup->setPlanner(std::make_shared<Planner>(si));
        const ompl::base::PlannerStatus status = setup->solve(ompl::base::timedPlannerTerminationCondition(2.0));
        ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
        const ompl::geometric::PathGeometric &path = setup->getSolutionPath();
        for (std::size_t i = 0u; i + 1u < path.getStateCount(); ++i)
        {
            const double *p = path.getState(i)->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            const double *q = path.getState(i + 1u)->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            EXPECT_TRUE(si->checkMotion(path.getState(i), path.getState(i + 1u)))
                << "segment " << i << " of " << path.getStateCount() - 1u << ": (" << p[0] << ", " << p[1] << ") -> ("
                << q[0] << ", " << q[1] << ")";
        }
        // Going around through the gap is at least 2 * sqrt(0.3^2 + 0.7^2) long; through the wall it is 0.6.
        EXPECT_GT(path.length(), 1.5);
    }
}  // namespace

TEST(EitstarMotionResolution, ChecksEdgesAtTheMotionValidatorsResolution)
{
    expectPathGoesAroundTheWall<gitstar::EITstar>();
}

TEST(GitstarMotionResolution, ChecksEdgesAtTheMotionValidatorsResolution)
{
    expectPathGoesAroundTheWall<gitstar::GITstar>();
}
