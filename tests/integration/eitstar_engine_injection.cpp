// The engine is configured by injection, as GIT* will configure it: features are notified, potential and
// importance are read only by keys that ask for them, and other keys and policies still give valid, improving
// solutions.
#include <gtest/gtest.h>

#include <ompl/util/Console.h>

#include "eitstar_fixtures.h"
#include "eitstar_test_planners.h"

using namespace gitstar;
using namespace gitstar::eitstar_test;

namespace
{
    void expectValidSolution(ompl::geometric::SimpleSetup &setup)
    {
        const auto &si = setup.getSpaceInformation();
        auto &path = setup.getSolutionPath();
        ASSERT_GE(path.getStateCount(), 2u);
        EXPECT_LT(si->distance(path.getState(0), setup.getProblemDefinition()->getStartState(0)), 1e-12);
        EXPECT_TRUE(setup.getProblemDefinition()->getGoal()->isSatisfied(path.getStates().back()));
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            EXPECT_TRUE(si->checkMotion(path.getState(i), path.getState(i + 1)));
        }
    }
}  // namespace

TEST(EitstarEngineInjection, FeaturesAreNotifiedButNotQueriedByEitKey)
{
    auto setup = makeSetup(dividingWalls(4u), 1e-4);
    auto features = std::make_shared<CountingFeatures>();
    auto planner =
        std::make_shared<InjectedPlanner>(setup->getSpaceInformation(), std::make_unique<informed::EitReverseKey>(),
                                          std::make_unique<informed::EitForwardPolicy>(), features);
    setup->setPlanner(planner);
    ASSERT_EQ(setup->solve(1.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(features->invalidSamples, 0u);
    EXPECT_GE(features->addedStates, planner->engine().numStates());
    EXPECT_TRUE(features->lastAddedValid);
    EXPECT_GT(features->expansions, 0u);
    EXPECT_GT(features->expandedNeighbours, features->expansions);
    EXPECT_EQ(features->potentialQueries, 0u);
    EXPECT_EQ(features->importanceQueries, 0u);
    // Every state that left the graph was announced.
    EXPECT_EQ(features->addedStates - features->removedStates, planner->engine().numStates());
    const auto clearsBefore = features->clears;
    planner->clear();
    EXPECT_GT(features->clears, clearsBefore);
}

TEST(EitstarEngineInjection, KeysThatNeedFeaturesReceiveThem)
{
    auto setup = makeSetup(dividingWalls(2u), 1e-4);
    auto features = std::make_shared<CountingFeatures>();
    auto key = std::make_unique<FeatureReadingKey>();
    const FeatureReadingKey *keyView = key.get();
    auto planner = std::make_shared<InjectedPlanner>(setup->getSpaceInformation(), std::move(key),
                                                     std::make_unique<informed::EitForwardPolicy>(), features);
    setup->setPlanner(planner);
    ASSERT_EQ(setup->solve(0.5), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(features->potentialQueries, 0u);
    EXPECT_GT(features->importanceQueries, 0u);
    EXPECT_TRUE(keyView->sawPotential);
    EXPECT_TRUE(keyView->sawImportance);
    expectValidSolution(*setup);
}

TEST(EitstarEngineInjection, OtherKeysAndPoliciesStillGiveValidImprovingSolutions)
{
    for (unsigned int dimension : {2u, 4u})
    {
        auto setup = makeSetup(dividingWalls(dimension), 1e-4);
        auto planner =
            std::make_shared<InjectedPlanner>(setup->getSpaceInformation(), std::make_unique<EffortOnlyKey>(),
                                              std::make_unique<AdaptivePolicy>(), nullptr);
        setup->setPlanner(planner);
        std::vector<double> costs;
        setup->getProblemDefinition()->setIntermediateSolutionCallback(
            [&costs](const ompl::base::Planner *, const std::vector<const ompl::base::State *> &,
                     const ompl::base::Cost cost) { costs.push_back(cost.value()); });
        ASSERT_EQ(setup->solve(2.0), ompl::base::PlannerStatus::EXACT_SOLUTION) << dimension;
        expectValidSolution(*setup);
        for (std::size_t i = 1; i < costs.size(); ++i)
        {
            EXPECT_LT(costs[i], costs[i - 1]);
        }
    }
}
