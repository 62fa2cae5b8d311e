#include "gitstar/planner/bench/SolutionMonitor.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <utility>

namespace gitstar
{
    namespace bench
    {
        SolutionMonitor::SolutionMonitor(ompl::base::ProblemDefinitionPtr pdef, const RunClock &clock,
                                         std::chrono::microseconds period)
            : pdef_(std::move(pdef)), clock_(clock), period_(period)
        {
            thread_ = std::thread([this] { poll(); });
        }

        SolutionMonitor::~SolutionMonitor()
        {
            stop();
        }

        void SolutionMonitor::watch(std::function<std::string()> bestCostProperty)
        {
            std::lock_guard<std::mutex> lock(mutex_);
            bestCostProperty_ = std::move(bestCostProperty);
        }

        void SolutionMonitor::report(double time, double cost)
        {
            if (!std::isfinite(cost))
            {
                return;
            }
            std::lock_guard<std::mutex> lock(mutex_);
            observations_.push_back({time, cost});
        }

        void SolutionMonitor::stop()
        {
            if (thread_.joinable())
            {
                stopping_ = true;
                thread_.join();
                pollOnce();
            }
        }

        std::vector<CostSample> SolutionMonitor::improvements() const
        {
            std::vector<CostSample> observations;
            {
                std::lock_guard<std::mutex> lock(mutex_);
                observations = observations_;
            }
            // The earliest time a cost (or a better one) was seen by any source is when that cost became
            // available; sort by time, then keep only strict improvements.
            std::stable_sort(observations.begin(), observations.end(),
                             [](const CostSample &a, const CostSample &b) { return a.time < b.time; });
            std::vector<CostSample> improvements;
            double best = std::numeric_limits<double>::infinity();
            for (const CostSample &observation : observations)
            {
                if (observation.cost < best)
                {
                    best = observation.cost;
                    improvements.push_back(observation);
                }
            }
            return improvements;
        }

        void SolutionMonitor::poll()
        {
            while (!stopping_)
            {
                pollOnce();
                std::this_thread::sleep_for(period_);
            }
        }

        void SolutionMonitor::pollOnce()
        {
            // Each observation is stamped after it is read, never before: a poll thread preempted between taking
            // the time and reading would otherwise date a later solution too early (on a loaded machine we saw a
            // 0.14 ms "first solution" that really came milliseconds later). Late by the read at worst.
            std::function<std::string()> property;
            {
                std::lock_guard<std::mutex> lock(mutex_);
                property = bestCostProperty_;
            }
            if (property)
            {
                // Planners report "inf" or garbage before their first solution; only finite numbers count.
                const std::string text = property();
                const double readAt = clock_.elapsed();
                char *end = nullptr;
                const double cost = std::strtod(text.c_str(), &end);
                if (end != text.c_str())
                {
                    report(readAt, cost);
                }
            }
            // Reading the solutions copies them; do so only when a new one was added.
            const unsigned int count = pdef_->getSolutionCount();
            if (count != lastSolutionCount_ && pdef_->hasExactSolution())
            {
                lastSolutionCount_ = count;
                const std::vector<ompl::base::PlannerSolution> solutions = pdef_->getSolutions();
                const double readAt = clock_.elapsed();
                for (const ompl::base::PlannerSolution &solution : solutions)
                {
                    if (!solution.approximate_ && solution.path_)
                    {
                        const double cost = solution.opt_
                                                ? solution.cost_.value()
                                                : solution.path_->cost(pdef_->getOptimizationObjective()).value();
                        report(readAt, cost);
                    }
                }
            }
        }
    }  // namespace bench
}  // namespace gitstar
