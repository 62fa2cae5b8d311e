// gitstar-bench: measures planners on the paper's benchmark problems, PDT-style, and reports success rates,
// t_init, c_init, c_final and collision checks as a table, CSV or JSON, optionally with an OMPL benchmark log
// and a cost-over-time plot.

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include <ompl/util/Console.h>
#include <CLI/CLI.hpp>

#include "gitstar/planner/bench/OmplLog.h"
#include "gitstar/planner/bench/PlannerFactory.h"
#include "gitstar/planner/bench/Plot.h"
#include "gitstar/planner/bench/Report.h"
#include "gitstar/planner/bench/Runner.h"
#include "gitstar/planner/bench/Statistics.h"
#include "gitstar/planner/problems/Problem.h"
#include "gitstar/planner/robot/PackagePath.h"
#include "gitstar/planner/scene/SceneLoader.h"

namespace
{
    constexpr int usageError = 2;
    constexpr int runtimeError = 1;

    /** A bad command line: its message names the argument. */
    class UsageError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    struct Arguments
    {
        std::string problem{"dividing_walls"};
        unsigned int dimension{4u};
        std::string planners{"gitstar,eitstar,rrtconnect,bitstar,abitstar,aitstar"};
        std::string heuristic;
        bool noPotentialField{false};
        bool noSamplingGuide{false};
        bool noDynamicImportance{false};
        bool noAdaptiveInflation{false};
        bool noAdaptiveTruncation{false};
        int runs{10};
        std::optional<double> time;
        std::int64_t seed{1};
        std::int64_t instance{1};
        double resolution{5e-6};
        std::string format{"table"};
        std::string omplLog;
        std::string plot;
        std::string clock{"wall"};
        bool verbose{false};
    };

    std::vector<std::string> splitList(const std::string &text)
    {
        std::vector<std::string> items;
        std::string item;
        for (const char c : text + ",")
        {
            if (c == ',')
            {
                if (!item.empty())
                {
                    items.push_back(item);
                }
                item.clear();
            }
            else if (c != ' ')
            {
                item += c;
            }
        }
        return items;
    }

    /** Builds the problem, translating the field named by makeProblem into the option that set it. */
    gitstar::problems::ProblemPtr makeProblem(const Arguments &arguments)
    {
        gitstar::problems::ProblemSpec spec;
        spec.name = arguments.problem;
        spec.dimension = arguments.dimension;
        spec.instance = static_cast<unsigned int>(arguments.instance);
        spec.resolution = arguments.resolution;
        // Scene files' package:// names (URDF and object meshes, octrees) find their packages like ROS tools do.
        spec.packagePath = gitstar::robot::packagePathFromEnvironment();
        spec.samplingGuide = !arguments.noSamplingGuide;
        try
        {
            return gitstar::problems::makeProblem(spec);
        }
        catch (const std::invalid_argument &error)
        {
            const std::string message = error.what();
            for (const std::string field : {"dim", "instance", "resolution"})
            {
                if (message.compare(0u, field.size() + 1u, field + ":") == 0)
                {
                    throw UsageError("--" + message);
                }
            }
            throw UsageError("--problem: " + message);
        }
        catch (const gitstar::scene::SceneLoadError &error)
        {
            // A bad scene file is a bad --problem, like a robot that cannot be built from it.
            throw UsageError("--problem: " + std::string(error.what()));
        }
    }

    bool isGitstar(const std::string &planner)
    {
        return planner == "gitstar" || planner.rfind("gitstar:", 0u) == 0u || planner.rfind("gitstar@", 0u) == 0u;
    }

    /** The planner names to run: --heuristic and the GIT* feature switches are applied to every gitstar entry,
        and each name is checked by building its planner once on the problem. */
    std::vector<std::string> parsePlanners(const Arguments &arguments, const gitstar::problems::Problem &problem)
    {
        std::vector<std::string> planners = splitList(arguments.planners);
        if (planners.empty())
        {
            throw UsageError("--planners: no planner given; expected a comma-separated list");
        }
        const auto si = problem.makeSetup()->getSpaceInformation();
        for (std::string &planner : planners)
        {
            if (isGitstar(planner))
            {
                if (!arguments.heuristic.empty() && planner.rfind("gitstar:", 0u) != 0u)
                {
                    planner.insert(7u, ":" + arguments.heuristic);
                }
                const std::pair<bool, const char *> switches[] = {
                    {arguments.noPotentialField, "@use_potential_field=0"},
                    {arguments.noDynamicImportance, "@use_dynamic_importance=0"},
                    {arguments.noAdaptiveInflation, "@use_adaptive_inflation=0"},
                    {arguments.noAdaptiveTruncation, "@use_adaptive_truncation=0"}};
                for (const auto &[off, parameter] : switches)
                {
                    planner += off ? parameter : "";
                }
            }
            try
            {
                gitstar::PlannerFactory::create(planner, si);
            }
            catch (const std::invalid_argument &error)
            {
                const bool fromHeuristicFlag = !arguments.heuristic.empty() && isGitstar(planner) &&
                                               std::string(error.what()).find("heuristic") != std::string::npos;
                throw UsageError(std::string(fromHeuristicFlag ? "--heuristic: " : "--planners: ") + error.what());
            }
        }
        return planners;
    }

    /** Validates what CLI11 cannot express as a type. */
    void validate(const Arguments &arguments)
    {
        if (arguments.runs < 1)
        {
            throw UsageError("--runs: must be at least 1, got " + std::to_string(arguments.runs));
        }
        if (arguments.time && (!std::isfinite(*arguments.time) || *arguments.time <= 0.0))
        {
            throw UsageError("--time: must be a positive number of seconds");
        }
        if (arguments.seed < 1 || arguments.seed > 0xffffffffLL - arguments.runs)
        {
            throw UsageError("--seed: must be in [1, 2^32 - 1 - runs], got " + std::to_string(arguments.seed));
        }
        if (arguments.instance < 1 || arguments.instance > 1000)
        {
            throw UsageError("--instance: must be in [1, 1000], got " + std::to_string(arguments.instance));
        }
        if (arguments.format != "table" && arguments.format != "csv" && arguments.format != "json")
        {
            throw UsageError("--format: must be table, csv or json, got '" + arguments.format + "'");
        }
    }

    /** Progress on stderr: one line rewritten in place on a terminal, else one line per finished planner. */
    class Progress
    {
    public:
        Progress() : interactive_(::isatty(STDERR_FILENO) == 1) {}

        void update(const std::string &planner, int done, int total, double seconds)
        {
            if (interactive_)
            {
                std::cerr << "\r[" << planner << ' ' << done << '/' << total << "]   " << std::flush;
                if (done == total)
                {
                    std::cerr << "\r[" << planner << ' ' << done << '/' << total << "] " << seconds << " s\n";
                }
            }
            else if (done == total)
            {
                std::cerr << '[' << planner << ' ' << done << '/' << total << "] " << seconds << " s" << std::endl;
            }
        }

    private:
        bool interactive_;
    };

    int run(const Arguments &arguments)
    {
        validate(arguments);
        ompl::msg::setLogLevel(arguments.verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);
        const gitstar::problems::ProblemPtr problem = makeProblem(arguments);
        const std::vector<std::string> planners = parsePlanners(arguments, *problem);
        const double budget = arguments.time ? *arguments.time : problem->defaultBudget();
        const auto firstSeed = static_cast<std::uint32_t>(arguments.seed);
        const gitstar::bench::ClockKind clock = gitstar::bench::clockKindFromString(arguments.clock);

        const gitstar::bench::Runner runner;
        Progress progress;
        std::vector<gitstar::bench::PlannerRuns> results;
        const auto started = std::chrono::steady_clock::now();
        for (const std::string &planner : planners)
        {
            gitstar::bench::PlannerRuns plannerRuns{planner, {}};
            const auto plannerStarted = std::chrono::steady_clock::now();
            for (int i = 0; i < arguments.runs; ++i)
            {
                gitstar::bench::RunRequest request;
                request.problem = problem;
                request.planner = planner;
                request.budget = budget;
                request.clock = clock;
                // Run i of every planner uses the same seed, so planners are compared on the same seeds.
                request.seed = firstSeed + static_cast<std::uint32_t>(i);
                plannerRuns.runs.push_back(runner.run(request));
                progress.update(
                    planner, i + 1, arguments.runs,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - plannerStarted).count());
            }
            results.push_back(std::move(plannerRuns));
        }
        const double totalDuration = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

        gitstar::bench::BenchmarkReport report;
        report.problem = problem->name();
        report.label = problem->label();
        report.dimension = problem->dimension();
        report.budget = budget;
        report.clock = clock;
        report.runs = static_cast<unsigned int>(arguments.runs);
        report.resolution = arguments.resolution;
        report.seed = firstSeed;
        report.instance = static_cast<unsigned int>(arguments.instance);
        for (const gitstar::bench::PlannerRuns &plannerRuns : results)
        {
            report.summaries.push_back(gitstar::bench::summarise(plannerRuns.planner, plannerRuns.runs));
        }

        if (arguments.format == "json")
        {
            std::cout << gitstar::bench::formatJson(report);
        }
        else if (arguments.format == "csv")
        {
            std::cout << gitstar::bench::formatCsv(report);
        }
        else
        {
            std::cout << gitstar::bench::formatTable(report);
        }
        std::cout.flush();

        if (!arguments.omplLog.empty())
        {
            gitstar::bench::OmplLogExperiment experiment;
            experiment.name = problem->label();
            experiment.budget = budget;
            experiment.runCount = report.runs;
            experiment.seed = firstSeed;
            experiment.resolution = arguments.resolution;
            experiment.instance = report.instance;
            experiment.totalDuration = totalDuration;
            gitstar::bench::writeOmplLog(arguments.omplLog, *problem, experiment, results);
        }
        if (!arguments.plot.empty())
        {
            std::ostringstream title;
            title << problem->label() << ": " << arguments.runs << " runs, budget " << budget << " s";
            gitstar::bench::plotCostOverTime(arguments.plot, title.str(), results, budget);
        }
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    Arguments arguments;
    CLI::App app{"Measures planners on the GIT* paper's benchmark problems, as PDT does."};
    std::string problemNames;
    for (const std::string &name : gitstar::problems::builtinProblemNames())
    {
        problemNames += (problemNames.empty() ? "" : "|") + name;
    }
    std::string plannerNames;
    for (const std::string &name : gitstar::PlannerFactory::names())
    {
        plannerNames += (plannerNames.empty() ? "" : ",") + name;
    }
    double time = 0.0;
    app.add_option("--problem", arguments.problem, problemNames)->capture_default_str();
    app.add_option("--dim", arguments.dimension, "dimension of the hypercube problems (>= 2)")->capture_default_str();
    app.add_option("--planners", arguments.planners,
                   "comma-separated list of " + plannerNames +
                       "; gitstar:HEURISTIC picks a heuristic, NAME@param=value sets a declared planner parameter")
        ->capture_default_str();
    app.add_option("--heuristic", arguments.heuristic,
                   "G-heuristic for every gitstar planner without one: a built-in name (paper, eit), a file, or text");
    app.add_flag("--no-potential-field", arguments.noPotentialField, "gitstar: switch the potential field off");
    app.add_flag("--no-dynamic-importance", arguments.noDynamicImportance, "gitstar: switch dynamic importance off");
    app.add_flag("--no-adaptive-inflation", arguments.noAdaptiveInflation,
                 "gitstar: inflation 1 after the first solution, as EIT*");
    app.add_flag("--no-adaptive-truncation", arguments.noAdaptiveTruncation, "gitstar: no truncation, as EIT*");
    app.add_flag("--no-sampling-guide", arguments.noSamplingGuide,
                 "scenes: plan without the file's goal_approach / start_retreat waypoints");
    app.add_option("--runs", arguments.runs, "runs per planner, seeds seed .. seed + runs - 1")->capture_default_str();
    CLI::Option *timeOption = app.add_option("--time", time, "budget per run in seconds (default: the paper's)");
    app.add_option("--seed", arguments.seed, "seed of the first run")->capture_default_str();
    app.add_option("--instance", arguments.instance, "Random Rectangles: the k-th solvable layout")
        ->capture_default_str();
    app.add_option("--resolution", arguments.resolution, "validity-checking resolution, fraction of max extent")
        ->capture_default_str();
    app.add_option("--format", arguments.format, "table|csv|json")->capture_default_str();
    app.add_option("--clock", arguments.clock,
                   "what --time and every reported time count: wall (seconds) or cpu (CPU seconds of the planner "
                   "thread, for a machine shared with other work)")
        ->check(CLI::IsMember({"wall", "cpu"}))
        ->capture_default_str();
    app.add_option("--ompl-log", arguments.omplLog, "also write an ompl::tools::Benchmark log to this file");
    app.add_option("--plot", arguments.plot, "also draw median cost and success over time into this PNG");
    app.add_flag("--verbose", arguments.verbose, "show OMPL's informational output");

    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::CallForHelp &help)
    {
        return app.exit(help);
    }
    catch (const CLI::ParseError &error)
    {
        std::cerr << "gitstar-bench: " << error.what() << std::endl;
        return usageError;
    }
    if (timeOption->count() > 0u)
    {
        arguments.time = time;
    }

    try
    {
        return run(arguments);
    }
    catch (const UsageError &error)
    {
        std::cerr << "gitstar-bench: " << error.what() << std::endl;
        return usageError;
    }
    catch (const std::exception &error)
    {
        std::cerr << "gitstar-bench: " << error.what() << std::endl;
        return runtimeError;
    }
}
