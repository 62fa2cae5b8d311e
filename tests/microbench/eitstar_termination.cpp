// How long solve takes to return after its termination condition fires: mid-sampling (a slow validity check
// makes one batch take ~0.2 s) and mid-edge (a 1e-8 resolution makes one edge tens of millions of checks).
// Counters give the delay in milliseconds.
//   bench_eitstar_termination
#include <benchmark/benchmark.h>

#include <chrono>

#include <ompl/util/Console.h>

#include "../integration/eitstar_fixtures.h"
#include "gitstar/planner/EITstar.h"

namespace
{
    class SlowChecker : public ompl::base::StateValidityChecker
    {
    public:
        explicit SlowChecker(const ompl::base::SpaceInformationPtr &si) : ompl::base::StateValidityChecker(si) {}
        bool isValid(const ompl::base::State *) const override
        {
            const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(20);
            while (std::chrono::steady_clock::now() < until)
            {
            }
            return true;
        }
    };

    void measure(benchmark::State &state, bool duringSampling)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        double worst = 0.0, total = 0.0;
        for (auto _ : state)
        {
            auto setup = duringSampling
                             ? gitstar::eitstar_test::makeSetup(gitstar::eitstar_test::emptyCube(4u), 1e-3)
                             : gitstar::eitstar_test::makeSetup(gitstar::eitstar_test::wallWithGap(4u, 0.05), 1e-8);
            auto planner = std::make_shared<gitstar::EITstar>(setup->getSpaceInformation());
            if (duringSampling)
            {
                setup->setStateValidityChecker(std::make_shared<SlowChecker>(setup->getSpaceInformation()));
                planner->setBatchSize(10000u);
            }
            setup->setPlanner(planner);
            setup->setup();
            const auto fire = std::chrono::steady_clock::now() + std::chrono::milliseconds(50);
            planner->solve(
                ompl::base::PlannerTerminationCondition([fire] { return std::chrono::steady_clock::now() >= fire; }));
            const double delay =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - fire).count();
            worst = std::max(worst, delay);
            total += delay;
        }
        state.counters["delay_mean_ms"] = total / static_cast<double>(state.iterations());
        state.counters["delay_max_ms"] = worst;
    }
}  // namespace

BENCHMARK_CAPTURE(measure, DuringSampling, true)->Iterations(20)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(measure, DuringEdgeCheck, false)->Iterations(20)->Unit(benchmark::kMillisecond);
