#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <ompl/base/ProblemDefinition.h>

#include "gitstar/planner/bench/RunClock.h"
#include "gitstar/planner/bench/RunResult.h"

namespace gitstar
{
    namespace bench
    {
        /** Observes a planner's solutions from outside, as PDT does, so that the time of each improvement does not
            depend on when (or whether) the planner reports it.

            A thread polls the problem definition for exact solutions and, once watch() gave it one, the planner's
            "best cost" progress property, every period. The planner's intermediate-solution callback may report
            too (report()). Each source can be late, none is early, so an improvement takes the earliest time any
            source saw it. The thread starts in the constructor and stops in stop() or the destructor. */
        class SolutionMonitor
        {
        public:
            SolutionMonitor(ompl::base::ProblemDefinitionPtr pdef, const RunClock &clock,
                            std::chrono::microseconds period);
            ~SolutionMonitor();

            SolutionMonitor(const SolutionMonitor &) = delete;
            SolutionMonitor &operator=(const SolutionMonitor &) = delete;

            /** Also poll this progress property (returning a cost as text); call before solve(). */
            void watch(std::function<std::string()> bestCostProperty);

            /** An exact solution of this cost exists at this time. Thread-safe. */
            void report(double time, double cost);

            /** Polls once more, then stops and joins the thread. Idempotent. */
            void stop();

            /** The improvements seen so far, in time order and strictly decreasing in cost. */
            std::vector<CostSample> improvements() const;

        private:
            void poll();
            void pollOnce();

            ompl::base::ProblemDefinitionPtr pdef_;
            const RunClock &clock_;
            std::chrono::microseconds period_;

            mutable std::mutex mutex_;
            std::vector<CostSample> observations_;
            std::function<std::string()> bestCostProperty_;
            unsigned int lastSolutionCount_{0u};

            std::atomic<bool> stopping_{false};
            std::thread thread_;
        };
    }  // namespace bench
}  // namespace gitstar
