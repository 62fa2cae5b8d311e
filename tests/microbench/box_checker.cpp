// Throughput of the BoxWorld validity test on random queries, with 35 PDT-sized boxes (random_rectangles_pdt)
// and, for comparison, through OMPL's StateValidityChecker interface. Items per second = checks per second.

#include <memory>
#include <vector>

#include <benchmark/benchmark.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "gitstar/planner/problems/BoxProblem.h"
#include "gitstar/planner/problems/BoxValidityChecker.h"
#include "gitstar/planner/problems/PortableRandom.h"
#include "gitstar/planner/problems/RandomRectangles.h"

namespace
{
    using namespace gitstar::problems;

    constexpr std::size_t queryCount = 1u << 14u;

    BoxWorld pdtWorld(unsigned int n)
    {
        BoxWorld world = BoxWorld::unitHypercube(n);
        for (const AlignedBox &box : randomRectanglesLayout(RandomRectanglesVariant::Pdt, n, 1u))
        {
            world.addObstacle(box);
        }
        return world;
    }

    std::vector<double> randomQueries(unsigned int n)
    {
        PortableRandom random({7u, n});
        std::vector<double> queries(queryCount * n);
        for (double &x : queries)
        {
            x = random.uniform01();
        }
        return queries;
    }

    void rawBoxCheck(benchmark::State &state)
    {
        const auto n = static_cast<unsigned int>(state.range(0));
        const BoxWorld world = pdtWorld(n);
        const std::vector<double> queries = randomQueries(n);
        // Counted outside the timed loop, so the loop measures the check alone.
        double valid = 0.0;
        for (std::size_t q = 0u; q < queryCount; ++q)
        {
            valid += world.isValid(queries.data() + q * n) ? 1.0 : 0.0;
        }
        state.counters["valid_fraction"] = valid / static_cast<double>(queryCount);
        std::size_t i = 0u;
        for (auto _ : state)
        {
            bool isValid = world.isValid(queries.data() + i * n);
            benchmark::DoNotOptimize(isValid);
            i = (i + 1u) & (queryCount - 1u);
        }
        state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
    }

    void omplBoxCheck(benchmark::State &state)
    {
        const auto n = static_cast<unsigned int>(state.range(0));
        auto space = std::make_shared<ompl::base::RealVectorStateSpace>(n);
        space->setBounds(0.0, 1.0);
        auto si = std::make_shared<ompl::base::SpaceInformation>(space);
        auto world = std::make_shared<const BoxWorld>(pdtWorld(n));
        const BoxValidityChecker checker(si, world);
        const std::vector<double> queries = randomQueries(n);
        std::vector<ompl::base::State *> states;
        for (std::size_t q = 0u; q < queryCount; ++q)
        {
            states.push_back(si->allocState());
            for (unsigned int d = 0u; d < n; ++d)
            {
                states.back()->as<ompl::base::RealVectorStateSpace::StateType>()->values[d] = queries[q * n + d];
            }
        }
        std::size_t i = 0u;
        for (auto _ : state)
        {
            bool isValid = checker.isValid(states[i]);
            benchmark::DoNotOptimize(isValid);
            i = (i + 1u) & (queryCount - 1u);
        }
        state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
        for (ompl::base::State *s : states)
        {
            si->freeState(s);
        }
    }
}  // namespace

BENCHMARK(rawBoxCheck)->Arg(4)->Arg(8)->Arg(16);
BENCHMARK(omplBoxCheck)->Arg(4)->Arg(8)->Arg(16);
