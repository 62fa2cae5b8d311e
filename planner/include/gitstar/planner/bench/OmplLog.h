#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gitstar/planner/bench/RunResult.h"
#include "gitstar/planner/problems/Problem.h"

namespace gitstar
{
    namespace bench
    {
        /** Describes the invocation that produced the runs, for the log's header. */
        struct OmplLogExperiment
        {
            std::string name;
            double budget{0.0};
            unsigned int runCount{0u};
            std::uint32_t seed{0u};
            double resolution{0.0};
            unsigned int instance{1u};
            /** Wall-clock seconds spent on all runs. */
            double totalDuration{0.0};
        };

        /** Writes the runs in ompl::tools::Benchmark's log format, which ompl_benchmark_statistics turns into a
            Planner Arena database. The text is written by OMPL's own Benchmark::saveResultsToFile from our
            measurements, so the format is exactly OMPL's while the numbers are the runner's PDT-style ones.

            Per run: "time REAL" (total run time), "time to first solution REAL", "initial solution cost REAL",
            "solution length REAL" (final cost), "solved BOOLEAN", "status ENUM", "collision checks INTEGER" and
            "seed INTEGER"; "inf" where a run failed. Progress: "best cost REAL" on a grid of 100 times per run.
            Throws std::runtime_error if the file cannot be written. */
        void writeOmplLog(const std::string &file, const problems::Problem &problem,
                          const OmplLogExperiment &experiment, const std::vector<PlannerRuns> &planners);
    }  // namespace bench
}  // namespace gitstar
