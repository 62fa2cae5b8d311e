// Side-by-side runs of our EIT* and OMPL 1.5.2's AIT*, ABIT* on the test fixtures' Dividing Walls (the benchmark
// suite's definition, 5e-6 resolution). Each benchmark iteration is one full planning run from planner
// construction; counters report medians over the runs:
//   bench_eitstar_planners --benchmark_repetitions=1 --benchmark_filter=DW
// t_init is observed from outside the planner (the termination condition polls the problem definition, and the
// intermediate-solution callback), and includes construction and setup, as PDT counts it. Budgets and times are
// the planning thread's CPU time, so that the figures stay meaningful on a loaded machine.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <vector>

#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/util/Console.h>

#include "../integration/eitstar_fixtures.h"
#include "gitstar/planner/EITstar.h"

namespace
{
    enum class PlannerKind
    {
        EitStar,
        AitStar,
        AbitStar
    };

    ompl::base::PlannerPtr makePlanner(PlannerKind kind, const ompl::base::SpaceInformationPtr &si)
    {
        switch (kind)
        {
            case PlannerKind::EitStar:
                return std::make_shared<gitstar::EITstar>(si);
            case PlannerKind::AitStar:
                return std::make_shared<ompl::geometric::AITstar>(si);
            case PlannerKind::AbitStar:
                return std::make_shared<ompl::geometric::ABITstar>(si);
        }
        return nullptr;
    }

    /** This thread's CPU time in seconds. */
    double cpuNow()
    {
        timespec now{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
        return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
    }

    double median(std::vector<double> values)
    {
        if (values.empty())
        {
            return std::numeric_limits<double>::infinity();
        }
        std::sort(values.begin(), values.end());
        const std::size_t n = values.size();
        return n % 2u == 1u ? values[n / 2u] : 0.5 * (values[n / 2u - 1u] + values[n / 2u]);
    }

    void runDividingWalls(benchmark::State &state, PlannerKind kind)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        const auto dimension = static_cast<unsigned int>(state.range(0));
        const double budget = dimension <= 4u ? 0.3 : 0.6;
        std::vector<double> initialTimes, initialCosts, finalCosts;
        unsigned int run = 0u;
        for (auto _ : state)
        {
            (void)run;
            auto setup = gitstar::eitstar_test::makeSetup(gitstar::eitstar_test::dividingWalls(dimension), 5e-6);
            const auto pdef = setup->getProblemDefinition();
            const auto objective = pdef->getOptimizationObjective();
            const double start = cpuNow();
            const double deadline = start + budget;
            double initialTime = std::numeric_limits<double>::infinity();
            double initialCost = std::numeric_limits<double>::infinity();
            const ompl::base::PlannerTerminationCondition ptc(
                [&]
                {
                    const double now = cpuNow();
                    if (std::isinf(initialTime) && pdef->hasExactSolution())
                    {
                        initialTime = now - start;
                        initialCost = pdef->getSolutionPath()->cost(objective).value();
                    }
                    return now >= deadline;
                });
            // Planners that do not register intermediate solutions with the problem may still report them here.
            pdef->setIntermediateSolutionCallback(
                [&](const ompl::base::Planner *, const std::vector<const ompl::base::State *> &,
                    const ompl::base::Cost cost)
                {
                    if (std::isinf(initialTime))
                    {
                        initialTime = cpuNow() - start;
                        initialCost = cost.value();
                    }
                });
            auto planner = makePlanner(kind, setup->getSpaceInformation());
            setup->setPlanner(planner);
            setup->setup();
            setup->solve(ptc);
            if (std::isinf(initialTime) && pdef->hasExactSolution())
            {
                initialTime = cpuNow() - start;
                initialCost = pdef->getSolutionPath()->cost(objective).value();
            }
            initialTimes.push_back(initialTime);
            initialCosts.push_back(initialCost);
            finalCosts.push_back(pdef->hasExactSolution() ? pdef->getSolutionPath()->cost(objective).value()
                                                          : std::numeric_limits<double>::infinity());
        }
        state.counters["t_init_med"] = median(initialTimes);
        state.counters["c_init_med"] = median(initialCosts);
        state.counters["c_final_med"] = median(finalCosts);
        state.counters["success"] = static_cast<double>(std::count_if(initialTimes.begin(), initialTimes.end(),
                                                                      [](double t) { return !std::isinf(t); })) /
                                    static_cast<double>(initialTimes.size());
    }
}  // namespace

BENCHMARK_CAPTURE(runDividingWalls, EITstar_DW, PlannerKind::EitStar)
    ->Arg(4)
    ->Arg(8)
    ->Iterations(21)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runDividingWalls, AITstar_DW, PlannerKind::AitStar)
    ->Arg(4)
    ->Arg(8)
    ->Iterations(21)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runDividingWalls, ABITstar_DW, PlannerKind::AbitStar)
    ->Arg(4)
    ->Arg(8)
    ->Iterations(21)
    ->Unit(benchmark::kMillisecond);
