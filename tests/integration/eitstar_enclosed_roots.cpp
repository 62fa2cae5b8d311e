// EIT* with a start or a goal that no edge can leave (a closed shell around it, like a hand inside an oven or in
// a shelf slot before any sample has landed next to it).
// - Start: once every start edge has failed, the forward queue is empty and nothing can use a reverse search
//   before the next batch, so the reverse search must give way to sampling instead of searching the whole graph.
// - Goal: the reverse search runs out of edges at once; such a batch proves the graph disconnected, and the next
//   batch grows with the graph instead of staying at the configured size.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include "eitstar_fixtures.h"
#include "gitstar/planner/EITstar.h"

using namespace gitstar;

namespace
{
    /** Start at 0.3, goal at 0.7; one of them inside a shell (outer width 0.2, cavity 0.004 wide, so that no
        sample lands inside). */
    eitstar_test::World enclosedRoot(unsigned int dimension, bool encloseStart)
    {
        eitstar_test::World world;
        world.dimension = dimension;
        world.start.assign(dimension, 0.3);
        world.goal.assign(dimension, 0.7);
        const std::vector<double> &root = encloseStart ? world.start : world.goal;
        world.obstacles.push_back(eitstar_test::boxAround(root, std::vector<double>(dimension, 0.2)));
        world.freeBoxes.push_back(eitstar_test::boxAround(root, std::vector<double>(dimension, 0.004)));
        return world;
    }

    struct Outcome
    {
        std::uint64_t iterations;
        std::uint64_t batches;
        std::size_t states;
        bool solved;
    };

    Outcome planForBatches(unsigned int dimension, bool encloseStart, std::uint64_t batches)
    {
        const auto setup = eitstar_test::makeSetup(enclosedRoot(dimension, encloseStart));
        auto planner = std::make_shared<EITstar>(setup->getSpaceInformation());
        planner->setSeed(11u);
        setup->setPlanner(planner);
        setup->setup();
        const informed::Engine &engine = planner->engine();
        const ompl::base::PlannerTerminationCondition ptc([&engine, batches]
                                                          { return engine.statistics().batches.get() >= batches; });
        const ompl::base::PlannerStatus status = planner->solve(ptc);
        return Outcome{engine.statistics().iterations.get(), engine.statistics().batches.get(), engine.numStates(),
                       status == ompl::base::PlannerStatus::EXACT_SOLUTION};
    }
}  // namespace

TEST(EitstarEnclosedRoots, BatchesDoNotSearchTheWholeGraphWhenNoStartEdgeIsValid)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Outcome outcome = planForBatches(4u, true, 30u);
    ASSERT_FALSE(outcome.solved);
    ASSERT_EQ(outcome.batches, 30u);
    ASSERT_GE(outcome.states, 2500u);
    // Searching the whole graph in every batch (the reference behaviour) took 4.8e5 iterations here, 1.6e4 per
    // batch. Stopping once the forward queue is empty leaves the reverse search only the way from the goal to the
    // start's neighbours: 3.1e4 iterations.
    EXPECT_LT(outcome.iterations, 100000u) << "iterations per batch: " << outcome.iterations / outcome.batches;
}

TEST(EitstarEnclosedRoots, BatchesGrowWithTheGraphWhileTheGoalCannotBeReached)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Outcome outcome = planForBatches(4u, false, 20u);
    ASSERT_FALSE(outcome.solved);
    ASSERT_EQ(outcome.batches, 20u);
    // Fixed batches of 100 would give 2,002 states; growing by a quarter of the graph from the fifth batch on gives
    // about 400 * 1.25^16 (the last batch may still be drawing).
    EXPECT_GT(outcome.states, 10000u) << "states after 20 batches: " << outcome.states;
}
