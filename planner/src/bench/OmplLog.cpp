#include "gitstar/planner/bench/OmplLog.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Time.h>

#include "gitstar/planner/bench/Statistics.h"

namespace gitstar
{
    namespace bench
    {
        namespace
        {
            std::string text(double value)
            {
                if (std::isinf(value))
                {
                    return "inf";
                }
                std::ostringstream out;
                out.precision(12);
                out << value;
                return out.str();
            }

            /** A Benchmark that is filled with results instead of running planners, only to reuse its writer. */
            class RecordedBenchmark : public ompl::tools::Benchmark
            {
            public:
                RecordedBenchmark(ompl::geometric::SimpleSetup &setup, const problems::Problem &problem,
                                  const OmplLogExperiment &experiment)
                    : ompl::tools::Benchmark(setup, experiment.name)
                {
                    std::ostringstream setupInfo;
                    setup.print(setupInfo);
                    exp_.setupInfo = setupInfo.str();
                    exp_.maxTime = experiment.budget;
                    exp_.maxMem = 0.0;
                    exp_.runCount = experiment.runCount;
                    exp_.startTime = ompl::time::now();
                    exp_.totalDuration = experiment.totalDuration;
                    exp_.seed = experiment.seed;
                    exp_.host = ompl::machine::getHostname();
                    exp_.cpuInfo = ompl::machine::getCPUInfo();
                    addExperimentParameter("problem_label", "TEXT", problem.label());
                    addExperimentParameter("dimension", "INTEGER", std::to_string(problem.dimension()));
                    addExperimentParameter("resolution", "REAL", text(experiment.resolution));
                    addExperimentParameter("instance", "INTEGER", std::to_string(experiment.instance));
                }

                void add(const PlannerRuns &planner)
                {
                    PlannerExperiment record;
                    record.name = planner.planner;
                    record.progressPropertyNames = {"best cost REAL", "time REAL"};
                    const std::vector<double> grid = uniformTimeGrid(exp_.maxTime, 100u);
                    for (const RunResult &run : planner.runs)
                    {
                        RunProperties properties;
                        properties["time REAL"] = text(run.totalTime);
                        properties["time to first solution REAL"] = text(run.initialTime);
                        properties["initial solution cost REAL"] = text(run.initialCost);
                        properties["solution length REAL"] = text(run.finalCost);
                        properties["solved BOOLEAN"] = run.success ? "1" : "0";
                        properties["status ENUM"] = std::to_string(run.status);
                        properties["collision checks INTEGER"] = std::to_string(run.collisionChecks);
                        properties["seed INTEGER"] = std::to_string(run.seed);
                        record.runs.push_back(properties);

                        // Benchmark writes each sample's values in map (alphabetical) order; the names above are
                        // listed in that order too.
                        RunProgressData progress;
                        for (const double time : grid)
                        {
                            progress.push_back({{"best cost REAL", text(run.costAt(time))}, {"time REAL", text(time)}});
                        }
                        record.runsProgressData.push_back(progress);
                    }
                    exp_.planners.push_back(record);
                }
            };
        }  // namespace

        void writeOmplLog(const std::string &file, const problems::Problem &problem,
                          const OmplLogExperiment &experiment, const std::vector<PlannerRuns> &planners)
        {
            const ompl::geometric::SimpleSetupPtr setup = problem.makeSetup();
            RecordedBenchmark benchmark(*setup, problem, experiment);
            for (const PlannerRuns &planner : planners)
            {
                benchmark.add(planner);
            }
            if (!benchmark.saveResultsToFile(file.c_str()))
            {
                throw std::runtime_error("cannot write the OMPL log '" + file + "'");
            }
        }
    }  // namespace bench
}  // namespace gitstar
