// gitstar-train: evolves G-heuristics for GIT* with reinforced genetic programming (see docs/training.md).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include <ompl/util/Console.h>
#include <CLI/CLI.hpp>

#include "gitstar/planner/rgp/Checkpoint.h"
#include "gitstar/planner/rgp/LocalEvaluator.h"
#include "gitstar/planner/rgp/Trainer.h"
#include "gitstar/planner/rgp/TrainingReport.h"

#ifdef GITSTAR_HAVE_REMOTE_EVALUATION
#include "ConnectionFlags.h"
#include "gitstar/client/RemoteEvaluator.h"
#endif

namespace
{
    namespace fs = std::filesystem;
    using namespace gitstar::rgp;

    std::string commandLine(int argc, char **argv)
    {
        std::string text;
        for (int i = 0; i < argc; ++i)
        {
            const std::string argument = argv[i];
            const bool quote = argument.find_first_of(" ;,#()") != std::string::npos;
            text += (i == 0 ? "" : " ") + (quote ? "'" + argument + "'" : argument);
        }
        return text;
    }

    /** Mirrors progress lines to stdout and DIR/training.log. */
    class ProgressLog
    {
    public:
        explicit ProgressLog(const std::string &path) : file_(path, std::ios::app) {}

        void line(const std::string &text)
        {
            std::cout << text << std::endl;
            file_ << text << '\n';
            file_.flush();
        }

    private:
        std::ofstream file_;
    };
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"gitstar-train: evolve GIT* G-heuristics with reinforced genetic programming"};
    TrainerOptions options;
    std::string out;
    std::string resume;
    std::size_t workers = 1u;
    std::string servers;
    std::size_t serverSlots = 0u;
    double serversWait = 600.0;
    std::string problems;
    std::string validation;
    double budgetHours = 0.0;
    double budgetScale = 1.0;
    bool noSimplify = false;
    bool verbose = false;
    std::string clock = "wall";

    app.add_option("--out", out, "Output directory")->required();
    auto *population =
        app.add_option("--population", options.population, "Population size")->check(CLI::PositiveNumber);
    auto *generations = app.add_option("--generations", options.generations, "Generations")->check(CLI::PositiveNumber);
    app.add_option("--runs", options.runs, "Runs per problem and heuristic")->check(CLI::PositiveNumber);
    app.add_option("--seed", options.seed, "Seed of the GP's random numbers");
    app.add_option("--resume", resume, "Continue from the newest checkpoint in this directory (or a checkpoint file)");
    app.add_option("--workers", workers, "Local worker threads")->check(CLI::PositiveNumber);
    app.add_option("--servers", servers,
                   "Comma-separated gitstar-server addresses (host:port or dns:///name:port): evaluate on them "
                   "through the Evaluate RPC instead of local threads");
    app.add_option("--server-slots", serverSlots,
                   "Evaluate calls in flight per --servers address (default 0: the server's worker count)");
    app.add_option("--servers-wait", serversWait, "Seconds to keep retrying while no server completes a job, then fail")
        ->check(CLI::PositiveNumber);
    app.add_option("--problems", problems,
                   "Training segments: ';' between segments, ',' between problems, e.g. "
                   "'DW-R4,RR-R4#1,GE-R4;DW-R8@0.3' (default: the paper's R^4 and R^8 suite)");
    app.add_option("--validation", validation,
                   "Validation problems, ',' separated (default: RR-R4#3,RR-R8#3,DW-R16,"
                   "RR-R16#1,GE-R16)");
    app.add_option("--budget-hours", budgetHours, "Wall-clock budget; no generation is started that would overrun it");
    app.add_option("--budget-scale", budgetScale, "Multiplies every per-run planning budget")
        ->check(CLI::PositiveNumber);
    app.add_option("--clock", clock,
                   "What run budgets and times count: wall (seconds) or cpu (CPU seconds of the planner thread, so "
                   "that other work on the machine does not distort the fitness)")
        ->check(CLI::IsMember({"wall", "cpu"}))
        ->capture_default_str();
    app.add_option("--early-runs", options.earlyRuns, "Runs per problem in the first --early-generations generations");
    app.add_option("--early-generations", options.earlyGenerations, "Generations that use --early-runs");
    app.add_option("--finalists", options.finalistCount, "Hall-of-fame members re-evaluated at the end");
    app.add_option("--finalist-runs", options.finalistRuns, "Runs per problem for the finalists and validation");
    app.add_option("--validation-count", options.validationCount, "Best individuals validated per generation (0: off)");
    app.add_option("--elite", options.eliteCount, "Elite individuals copied into the next generation");
    app.add_option("--max-depth", options.variation.maxDepth, "Maximum tree depth of generated and varied trees");
    app.add_option("--baseline", options.fitness.baselinePlanner, "Baseline planner (PlannerFactory name)");
    app.add_option("--candidate", options.fitness.candidatePlanner, "Planner that takes the candidate heuristics");
#ifdef GITSTAR_HAVE_REMOTE_EVALUATION
    gitstar::ConnectionOptions connection;
    gitstar::cli::addConnectionFlags(app, connection);
#endif
    app.add_flag("--no-simplify", noSimplify, "Do not simplify offspring before evaluation");
    app.add_flag("--verbose", verbose, "Show OMPL's informational output");
    CLI11_PARSE(app, argc, argv);
    // Thousands of runs would otherwise bury the progress lines under OMPL's per-run messages.
    ompl::msg::setLogLevel(verbose ? ompl::msg::LOG_DEBUG : ompl::msg::LOG_ERROR);
    options.initialisation.maxDepth = options.variation.maxDepth;
    options.simplifyOffspring = !noSimplify;
    options.wallClockBudget = budgetHours * 3600.0;
    options.fitness.clock = gitstar::bench::clockKindFromString(clock);

    try
    {
#ifndef GITSTAR_HAVE_REMOTE_EVALUATION
        if (!servers.empty())
        {
            throw std::invalid_argument(
                "--servers: this gitstar-train was built without the service (GITSTAR_BUILD_SERVICE=OFF), so it "
                "cannot evaluate remotely; use --workers for local threads");
        }
#endif
        fs::create_directories(fs::path(out) / "checkpoints");
        TrainingSet trainingSet = TrainingSet::paperDefault(budgetScale);
        if (!problems.empty())
        {
            trainingSet.segments = TrainingSet::parseSegments(problems, budgetScale);
        }
        if (!validation.empty())
        {
            trainingSet.validation = TrainingSet::parseSegments(validation, budgetScale).front().problems;
        }

        std::unique_ptr<TrainerState> resumedState;
        if (!resume.empty())
        {
            const std::string path = latestCheckpoint(resume);
            Checkpoint checkpoint = Checkpoint::load(path);
            const std::size_t requestedGenerations = options.generations;
            const double budget = options.wallClockBudget;
            if (population->count() > 0u && options.population != checkpoint.options.population)
            {
                throw std::invalid_argument("--population differs from the checkpoint's");
            }
            options = checkpoint.options;
            options.wallClockBudget = budget;
            if (generations->count() > 0u)
            {
                options.generations = requestedGenerations;
            }
            trainingSet = checkpoint.trainingSet;
            resumedState = std::make_unique<TrainerState>(std::move(checkpoint.state));
            std::cout << "resuming from " << path << " (generation " << resumedState->generation + 1u << " done)"
                      << std::endl;
        }

        std::unique_ptr<Evaluator> evaluatorOwner;
        if (servers.empty())
        {
            LocalEvaluator::Options local;
            local.workers = workers;
            evaluatorOwner = std::make_unique<LocalEvaluator>(local);
        }
#ifdef GITSTAR_HAVE_REMOTE_EVALUATION
        else
        {
            RemoteEvaluator::Options remote;
            remote.servers = RemoteEvaluator::parseServers(servers);
            remote.connection = connection;
            remote.slots = serverSlots;
            remote.giveUpAfterSeconds = serversWait;
            remote.log = [](const std::string &text) { std::cerr << "gitstar-train: " << text << std::endl; };
            evaluatorOwner = std::make_unique<RemoteEvaluator>(remote);
        }
#endif
        Evaluator &evaluator = *evaluatorOwner;
        Trainer trainer(options, trainingSet, evaluator);
        if (resumedState)
        {
            trainer.resume(std::move(*resumedState));
        }

        const std::string command = commandLine(argc, argv);
        ProgressLog log((fs::path(out) / "training.log").string());
        log.line("# " + command);
        log.line("# evaluator: " + evaluator.describe() + "; population " + std::to_string(options.population) +
                 ", generations " + std::to_string(options.generations) + ", runs " + std::to_string(options.runs) +
                 ", seed " + std::to_string(options.seed));
        const std::string csv = (fs::path(out) / "fitness.csv").string();
        trainer.onGeneration(
            [&](const GenerationStats &stats, const TrainerState &state)
            {
                double total = 0.0;
                for (const GenerationStats &done : state.history)
                {
                    total += done.seconds;
                }
                const double remaining = static_cast<double>(options.generations - (stats.generation + 1u));
                log.line(progressLine(stats, options.generations,
                                      remaining * total / static_cast<double>(state.history.size())));
                log.line("      best: " + stats.best);
                Checkpoint{options, trainingSet, state}.save(
                    (fs::path(out) / "checkpoints" / checkpointFileName(stats.generation)).string());
                writeFitnessCsv(csv, state.history);
            });

        const TrainingResult result = trainer.run();
        writeFitnessCsv(csv, trainer.state().history);
        const std::string png = (fs::path(out) / "fitness.png").string();
        if (!writeFitnessPlot(csv, png))
        {
            std::cerr << "warning: gnuplot could not draw " << png << std::endl;
        }
        writeHallOfFame((fs::path(out) / "hall_of_fame.json").string(), trainer.state().hallOfFame, result);
        writeBestHeuristic((fs::path(out) / "best.heuristic").string(), result, command);

        log.line("# finished after " + std::to_string(result.generationsCompleted) + " generations" +
                 (result.stoppedByBudget ? " (wall-clock budget reached)" : ""));
        log.line("# best (" + result.origin + "): " + result.best.toString());
        char figures[160];
        std::snprintf(figures, sizeof(figures), "# finalist fitness %.3f over %zu runs; validation fitness %s",
                      result.finalist.fitness, result.finalist.runs,
                      result.validation ? std::to_string(result.validation->fitness).c_str() : "n/a");
        log.line(figures);
        for (const ReferenceResult &reference : result.references)
        {
            log.line("# reference " + reference.name + ": training " + std::to_string(reference.training.fitness) +
                     (reference.validation ? ", validation " + std::to_string(reference.validation->fitness) : ""));
        }
        return 0;
    }
    catch (const std::exception &error)
    {
        std::cerr << "gitstar-train: " << error.what() << std::endl;
        return 1;
    }
}
