#include <gtest/gtest.h>

#include <cstdio>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/RandomNumbers.h>

#include "eitstar_fixtures.h"
#include "gitstar/planner/EITstar.h"

using namespace gitstar;

TEST(EitstarSolve, DividingWallsR4)
{
    ompl::RNG::setSeed(1);
    auto setup = eitstar_test::makeSetup(eitstar_test::dividingWalls(4), 5e-6);
    auto planner = std::make_shared<EITstar>(setup->getSpaceInformation());
    setup->setPlanner(planner);
    setup->setup();
    const auto status = setup->solve(ompl::base::timedPlannerTerminationCondition(1.0));
    EXPECT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
    std::printf("cost %f iterations %s\n", planner->bestCost().value(),
                planner->getPlannerProgressProperties().at("iterations INTEGER")().c_str());
}
