#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

#include "gitstar/planner/bench/RunClock.h"
#include "gitstar/planner/bench/RunResult.h"
#include "gitstar/planner/problems/Problem.h"

namespace gitstar
{
    namespace bench
    {
        /** Makes the planner of a run from the run's SpaceInformation. */
        using PlannerAllocator = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &)>;

        /** One run: a problem, a planner, a budget and a seed. */
        struct RunRequest
        {
            problems::ProblemPtr problem;
            /** A PlannerFactory name such as "aitstar" or "gitstar:paper"; also the name results carry. */
            std::string planner;
            /** Seconds on `clock`, counting planner construction and setup. */
            double budget{1.0};
            /** What the budget and every time of the result count: wall-clock seconds, or the planner thread's
                CPU seconds (for training and benchmarks on a shared machine; see ClockKind). */
            ClockKind clock{ClockKind::Wall};
            /** Seeds OMPL's random numbers for this run; see Runner. */
            std::uint32_t seed{1u};
            /** Optional: builds the planner instead of PlannerFactory::create(planner, si), e.g. for a heuristic
                that exists only in memory. */
            PlannerAllocator allocator{};
            /** Optional: polled by the planner; returning true ends the run early (e.g. a cancelled RPC). */
            std::function<bool()> cancelled{};
        };

        /** Measures planners the way PDT does, for gitstar-bench, the RGP trainer and the server alike.

            A run makes a fresh SimpleSetup from the problem, wraps its validity checker to count checks, seeds
            OMPL, then starts its clock and constructs, sets up and solves the planner until the budget (measured
            from the clock's start) is spent. Solutions are observed from outside by a SolutionMonitor polling the
            problem definition and the planner's "best cost" property, and by the intermediate-solution callback.

            Seeding: OMPL 1.5.2 derives every RNG's seed from one process-wide generator. RNG::setSeed() reseeds
            that generator even after RNGs exist (it logs an error saying otherwise, which the runner silences),
            so seeding just before the run's setup and planner are built makes their RNGs a function of the seed.
            Runs are therefore reproducible when they execute one at a time in a process; concurrent runs in
            one process draw from the shared generator in a racy order and are not. (Planners' own RNGs are private
            members, so per-planner setLocalSeed() is not available for OMPL's planners.) Timing differences still
            change how far anytime planners get, so only the run's course, not its time-dependent end, repeats. */
        class Runner
        {
        public:
            struct Options
            {
                /** How often the monitor polls for solutions. */
                std::chrono::microseconds pollPeriod{1000};
            };

            Runner() = default;
            explicit Runner(Options options) : options_(options) {}

            /** Runs once. Throws std::invalid_argument for an unknown planner or a non-positive budget. */
            RunResult run(const RunRequest &request) const;

        private:
            Options options_{};
        };

        /** Sets OMPL's seed generator without its "already started" error message. */
        void seedOmpl(std::uint32_t seed);
    }  // namespace bench
}  // namespace gitstar
