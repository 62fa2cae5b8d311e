// The random geometric graph: neighbourhoods stay the exact k nearest through batches and pruning (also while k
// grows past the k they were computed for), edge memory is symmetric, and blacklisted edges leave the
// neighbourhoods.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/goals/GoalState.h>

#include "../integration/eitstar_fixtures.h"
#include "gitstar/planner/informed/RandomGeometricGraph.h"

using namespace gitstar::informed;

namespace
{
    struct GraphFixture
    {
        ompl::geometric::SimpleSetupPtr setup;
        std::unique_ptr<RandomGeometricGraph> graph;

        explicit GraphFixture(unsigned int dimension)
        {
            setup = gitstar::eitstar_test::makeSetup(gitstar::eitstar_test::emptyCube(dimension), 1e-3);
            setup->setup();
            const auto &si = setup->getSpaceInformation();
            const auto &pdef = setup->getProblemDefinition();
            graph = std::make_unique<RandomGeometricGraph>(si, nullptr);
            graph->setConnectStartsToGoals(false);
            graph->setProblem(pdef);
            graph->addStart(pdef->getStartState(0));
            graph->addGoal(pdef->getGoal()->as<ompl::base::GoalState>()->getState());
            graph->startsOrGoalsChanged();
        }

        void addBatch(std::size_t size, double bestCost)
        {
            ASSERT_TRUE(graph->sampleBatch(size, bestCost, true, ompl::base::plannerNonTerminatingCondition()));
            graph->addPendingSamples(bestCost);
        }

        /** The k-1 nearest other live states, by brute force. */
        std::set<StateId> bruteForce(StateId id) const
        {
            const auto &si = setup->getSpaceInformation();
            std::vector<std::pair<double, StateId>> all;
            for (StateId other = 0; other < graph->idBound(); ++other)
            {
                if (other != id && graph->state(other).alive)
                {
                    all.emplace_back(si->distance(graph->state(id).raw, graph->state(other).raw), other);
                }
            }
            std::sort(all.begin(), all.end());
            const std::size_t count = std::min<std::size_t>(all.size(), graph->numNeighbours() - 1u);
            std::set<StateId> result;
            for (std::size_t i = 0; i < count; ++i)
            {
                result.insert(all[i].second);
            }
            return result;
        }

        void expectExactNeighbourhoods()
        {
            for (StateId id = 0; id < graph->idBound(); ++id)
            {
                if (!graph->state(id).alive || graph->state(id).isGoal)
                {
                    continue;
                }
                std::set<StateId> found;
                for (const auto &n : graph->neighbours(id))
                {
                    found.insert(n.id);
                    EXPECT_NEAR(n.distance,
                                setup->getSpaceInformation()->distance(graph->state(id).raw, graph->state(n.id).raw),
                                1e-12);
                }
                ASSERT_EQ(found, bruteForce(id)) << "state " << id;
            }
        }
    };
}  // namespace

TEST(EitstarGraph, NeighbourhoodsStayExactAcrossBatchesAndPruning)
{
    ompl::RNG::setSeed(3);
    GraphFixture fixture(4u);
    fixture.addBatch(100u, std::numeric_limits<double>::infinity());
    fixture.expectExactNeighbourhoods();
    // Query only some states between batches, so that neighbourhoods of different ages get updated.
    for (int batch = 0; batch < 6; ++batch)
    {
        fixture.addBatch(100u, std::numeric_limits<double>::infinity());
        for (StateId id = 0; id < fixture.graph->idBound(); id += 3u + static_cast<StateId>(batch))
        {
            fixture.graph->neighbours(id);
        }
    }
    fixture.expectExactNeighbourhoods();
    // Pruning to an ellipse removes states; ids get reused by the next batch.
    std::vector<StateId> prunable;
    const double bestCost = 1.9;
    fixture.graph->collectPrunable(bestCost, prunable);
    ASSERT_FALSE(prunable.empty());
    const std::size_t before = fixture.graph->numStates();
    fixture.graph->removeStates(prunable);
    EXPECT_EQ(fixture.graph->numStates(), before - prunable.size());
    fixture.expectExactNeighbourhoods();
    fixture.addBatch(150u, bestCost);
    fixture.expectExactNeighbourhoods();
}

TEST(EitstarGraph, EdgeMemoryIsSymmetricAndBlacklistLeavesNeighbourhoods)
{
    ompl::RNG::setSeed(4);
    GraphFixture fixture(2u);
    fixture.addBatch(50u, std::numeric_limits<double>::infinity());
    const StateId a = 5u;
    const StateId b = fixture.graph->neighbours(a).front().id;
    fixture.graph->neighbours(b);
    fixture.graph->setChecksDone(a, b, 3u);
    ASSERT_NE(fixture.graph->findEdge(b, a), nullptr);
    EXPECT_EQ(fixture.graph->findEdge(b, a)->checksDone, 3u);
    EXPECT_EQ(fixture.graph->edgeEffort(b, a, 10u), 7u);
    fixture.graph->markInvalid(a, b);
    EXPECT_EQ(fixture.graph->findEdge(b, a)->status, EdgeStatus::Invalid);
    for (const auto &n : fixture.graph->neighbours(a))
    {
        EXPECT_NE(n.id, b);
    }
    for (const auto &n : fixture.graph->neighbours(b))
    {
        EXPECT_NE(n.id, a);
    }
    fixture.graph->markValid(a, b);
    EXPECT_EQ(fixture.graph->edgeEffort(a, b, 10u), 0u);
}

TEST(EitstarGraph, StartsAndGoalsAreNeighboursWhenAsked)
{
    ompl::RNG::setSeed(5);
    GraphFixture fixture(4u);
    fixture.graph->setConnectStartsToGoals(true);
    fixture.addBatch(500u, std::numeric_limits<double>::infinity());
    const StateId start = fixture.graph->starts().front();
    const StateId goal = fixture.graph->goals().front();
    const auto &neighbours = fixture.graph->neighbours(start);
    EXPECT_TRUE(std::any_of(neighbours.begin(), neighbours.end(), [goal](const Neighbour &n) { return n.id == goal; }));
    EXPECT_EQ(neighbours.size(), fixture.graph->numNeighbours());  // k - 1 nearest plus the goal
}

TEST(EitstarGraph, NeighbourhoodsStayExactWhileKGrows)
{
    ompl::RNG::setSeed(6);
    GraphFixture fixture(7u);
    fixture.addBatch(100u, std::numeric_limits<double>::infinity());
    fixture.expectExactNeighbourhoods();
    const unsigned int firstK = fixture.graph->numNeighbours();
    // Small batches let k grow one at a time within the slack a neighbourhood is kept with, so that
    // neighbourhoods are extended incrementally across changes of k; a large one then exceeds the slack.
    for (int batch = 0; batch < 20; ++batch)
    {
        fixture.addBatch(100u, std::numeric_limits<double>::infinity());
        for (StateId id = 0; id < fixture.graph->idBound(); id += 1u + static_cast<StateId>(batch % 3))
        {
            fixture.graph->neighbours(id);
        }
    }
    fixture.expectExactNeighbourhoods();
    fixture.addBatch(1500u, std::numeric_limits<double>::infinity());
    EXPECT_GE(fixture.graph->numNeighbours(), firstK + 5u);
    fixture.expectExactNeighbourhoods();
}
