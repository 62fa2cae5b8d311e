#include "gitstar/planner/bench/Runner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "gitstar/planner/bench/CountingValidityChecker.h"
#include "gitstar/planner/bench/PlannerFactory.h"
#include "gitstar/planner/bench/SolutionMonitor.h"

namespace gitstar
{
    namespace bench
    {
        namespace
        {
            /** Restores OMPL's log level when it goes out of scope. */
            class ScopedLogLevel
            {
            public:
                explicit ScopedLogLevel(ompl::msg::LogLevel level) : previous_(ompl::msg::getLogLevel())
                {
                    ompl::msg::setLogLevel(level);
                }
                ~ScopedLogLevel() { ompl::msg::setLogLevel(previous_); }
                ScopedLogLevel(const ScopedLogLevel &) = delete;
                ScopedLogLevel &operator=(const ScopedLogLevel &) = delete;

            private:
                ompl::msg::LogLevel previous_;
            };

            bool startsWith(const std::string &text, const std::string &prefix)
            {
                return text.compare(0u, prefix.size(), prefix) == 0;
            }
        }  // namespace

        void seedOmpl(std::uint32_t seed)
        {
            // OMPL rejects 0 as a seed; map it to a valid one rather than letting OMPL warn and pick.
            ScopedLogLevel quiet(ompl::msg::LOG_NONE);
            ompl::RNG::setSeed(seed == 0u ? 1u : seed);
        }

        RunResult Runner::run(const RunRequest &request) const
        {
            if (!request.problem)
            {
                throw std::invalid_argument("problem: no problem given");
            }
            if (!std::isfinite(request.budget) || request.budget <= 0.0)
            {
                throw std::invalid_argument("time: the budget must be a positive number of seconds");
            }
            if (!request.allocator)
            {
                PlannerFactory::validate(request.planner);
            }

            RunResult result;
            result.problem = request.problem->label();
            result.planner = request.planner;
            result.seed = request.seed;
            result.budget = request.budget;

            seedOmpl(request.seed);
            const ompl::geometric::SimpleSetupPtr setup = request.problem->makeSetup();
            const ompl::base::SpaceInformationPtr &si = setup->getSpaceInformation();
            const ompl::base::ProblemDefinitionPtr &pdef = setup->getProblemDefinition();
            auto counter = std::make_shared<CountingValidityChecker>(si.get(), si->getStateValidityChecker());
            si->setStateValidityChecker(counter);
            si->setup();

            const RunClock clock(request.clock);
            SolutionMonitor monitor(pdef, clock, options_.pollPeriod);
            pdef->setIntermediateSolutionCallback(
                [&monitor, &clock](const ompl::base::Planner *, const std::vector<const ompl::base::State *> &,
                                   const ompl::base::Cost cost) { monitor.report(clock.elapsed(), cost.value()); });

            const ompl::base::PlannerPtr planner =
                request.allocator ? request.allocator(si) : PlannerFactory::create(request.planner, si);
            planner->setProblemDefinition(pdef);
            planner->setup();
            result.setupTime = clock.elapsed();

            const ompl::base::Planner::PlannerProgressProperties &properties = planner->getPlannerProgressProperties();
            for (const auto &property : properties)
            {
                if (startsWith(property.first, "best cost "))
                {
                    monitor.watch(property.second);
                }
            }

            const std::function<bool()> cancelled = request.cancelled;
            // OMPL calls the condition from the planner thread only, so the deadline's state needs no lock.
            auto deadline = std::make_shared<BudgetDeadline>(clock, request.budget);
            const ompl::base::PlannerTerminationCondition ptc(
                [deadline, cancelled] { return deadline->reached() || (cancelled && cancelled()); });
            const ompl::base::PlannerStatus status = planner->solve(ptc);
            result.totalTime = clock.elapsed();
            monitor.watch(nullptr);
            monitor.stop();

            result.status = static_cast<int>(ompl::base::PlannerStatus::StatusType(status));
            result.statusText = status.asString();
            result.improvements = monitor.improvements();
            // The monitor's last poll runs after solve() returned, but whatever it saw existed by then.
            for (CostSample &sample : result.improvements)
            {
                sample.time = std::min(sample.time, result.totalTime);
            }
            if (pdef->hasExactSolution() && result.improvements.empty())
            {
                // A solution the monitor could not price (no objective cost) still counts, at return time.
                const double cost = pdef->getSolutionPath()->cost(pdef->getOptimizationObjective()).value();
                result.improvements.push_back({result.totalTime, cost});
            }
            result.success = !result.improvements.empty();
            if (result.success)
            {
                result.initialTime = result.improvements.front().time;
                result.initialCost = result.improvements.front().cost;
                result.finalCost = result.improvements.back().cost;
            }

            result.collisionChecks = counter->calls();
            for (const auto &property : properties)
            {
                if (property.first.find("collision checks") != std::string::npos)
                {
                    result.plannerCounters[property.first] = property.second();
                }
            }
            pdef->setIntermediateSolutionCallback(nullptr);
            return result;
        }
    }  // namespace bench
}  // namespace gitstar
