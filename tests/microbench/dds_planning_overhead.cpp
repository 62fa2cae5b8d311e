// Does mirroring onto DDS slow planning down? Plans the same seeds with and without a DdsMirror publishing
// every improvement (with a subscriber in another process, so Cyclone really sends), interleaved, and reports
// the median time to the first solution (t_init) and the median final cost of each mode.
// Run: build/bin/bench_dds_planning_overhead
// Built only together with the DDS mirror (GITSTAR_BUILD_SERVICE=ON); otherwise this file is empty.
#if __has_include("gitstar/dds/DdsMirror.h")
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/util/Console.h>

#include "gitstar/dds/DdsMirror.h"
#include "gitstar/dds/LoopbackConfig.h"
#include "gitstar/planner/bench/PlannerFactory.h"
#include "gitstar/planner/bench/Runner.h"
#include "gitstar/planner/problems/Problem.h"

extern char **environ;

using namespace gitstar;

namespace
{
    struct PlanOutcome
    {
        double tInit{-1.0};
        double finalCost{-1.0};
        int updates{0};
    };

    /** Plans one seed for budget seconds; with a mirror, publishes every improvement as the server would. */
    PlanOutcome planOnce(const problems::ProblemPtr &problem, const std::string &plannerName, std::uint32_t seed,
                         double budget, dds::DdsMirror *mirror)
    {
        bench::seedOmpl(seed);
        const ompl::geometric::SimpleSetupPtr setup = problem->makeSetup();
        const ompl::base::SpaceInformationPtr si = setup->getSpaceInformation();
        const ompl::base::PlannerPtr planner = PlannerFactory::create(plannerName, si);
        planner->setProblemDefinition(setup->getProblemDefinition());
        planner->setup();

        PlanOutcome outcome;
        const auto start = std::chrono::steady_clock::now();
        dds::UpdateRecord update;
        update.requestId = "overhead-" + std::to_string(seed);
        update.resultCode = "SUCCESS";
        for (unsigned int j = 0; j < si->getStateDimension(); ++j)
        {
            update.jointNames.push_back("q" + std::to_string(j));
        }
        setup->getProblemDefinition()->setIntermediateSolutionCallback(
            [&](const ompl::base::Planner *, const std::vector<const ompl::base::State *> &states,
                const ompl::base::Cost cost)
            {
                const double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                if (outcome.tInit < 0.0)
                {
                    outcome.tInit = now;
                }
                outcome.finalCost = cost.value();
                ++outcome.updates;
                if (mirror != nullptr)
                {
                    update.sequence = static_cast<std::uint32_t>(outcome.updates);
                    update.cost = cost.value();
                    update.elapsedSeconds = now;
                    update.waypoints.resize(states.size());
                    for (std::size_t i = 0; i < states.size(); ++i)
                    {
                        si->getStateSpace()->copyToReals(update.waypoints[i], states[i]);
                    }
                    mirror->publish(update);
                }
            });
        planner->solve(ompl::base::timedPlannerTerminationCondition(budget));
        return outcome;
    }

    double median(std::vector<double> values)
    {
        values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return v < 0.0; }), values.end());
        if (values.empty())
        {
            return -1.0;
        }
        std::sort(values.begin(), values.end());
        return values[values.size() / 2];
    }
}  // namespace

static void BM_PlanningWithAndWithoutDds(benchmark::State &state)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    setenv("CYCLONEDDS_URI", dds::loopbackConfig().c_str(), 1);
    dds::MirrorOptions options;
    options.domainId = static_cast<std::uint32_t>(getpid() % 200) + 10;
    options.publishTrajectories = false;
    dds::DdsMirror mirror(options);

    // A subscriber in another process, printing everything it gets.
    const std::string binary = std::string(GITSTAR_BINARY_DIR) + "/bin/gitstar-dds-echo";
    std::vector<std::string> args{binary, "--domain", std::to_string(options.domainId), "--format", "json"};
    std::vector<char *> argv;
    for (std::string &arg : args)
    {
        argv.push_back(arg.data());
    }
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    pid_t subscriber = -1;
    posix_spawn(&subscriber, binary.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    mirror.waitForSubscribers(dds::MirrorTopic::PlanUpdates, 1, std::chrono::seconds(30));

    const std::string plannerName = PlannerFactory::isKnown("gitstar") ? "gitstar" : "rrtstar";
    const problems::ProblemPtr problem = problems::makeProblem(problems::ProblemSpec{"dividing_walls", 4, 1, 5e-6});
    const int runs = static_cast<int>(state.range(0));
    const double budget = 0.5;
    std::vector<double> tInitOff, tInitOn, costOff, costOn;
    double updatesOn = 0.0;
    for (auto _ : state)
    {
        for (int run = 0; run < runs; ++run)
        {
            const auto seed = static_cast<std::uint32_t>(run + 1);
            const PlanOutcome off = planOnce(problem, plannerName, seed, budget, nullptr);
            const PlanOutcome on = planOnce(problem, plannerName, seed, budget, &mirror);
            tInitOff.push_back(off.tInit);
            tInitOn.push_back(on.tInit);
            costOff.push_back(off.finalCost);
            costOn.push_back(on.finalCost);
            updatesOn += on.updates;
        }
    }
    if (subscriber > 0)
    {
        kill(subscriber, SIGTERM);
        waitpid(subscriber, nullptr, 0);
    }
    state.SetLabel(plannerName + " on DW-R4, " + std::to_string(runs) + " seeds x 0.5 s per mode");
    state.counters["t_init_off_ms"] = median(tInitOff) * 1e3;
    state.counters["t_init_on_ms"] = median(tInitOn) * 1e3;
    state.counters["c_final_off"] = median(costOff);
    state.counters["c_final_on"] = median(costOn);
    state.counters["updates_on"] = updatesOn / runs;
    state.counters["dds_errors"] = static_cast<double>(mirror.publishErrors());
}
BENCHMARK(BM_PlanningWithAndWithoutDds)->Arg(10)->Iterations(1)->Unit(benchmark::kSecond);

#endif  // __has_include("gitstar/dds/DdsMirror.h")
