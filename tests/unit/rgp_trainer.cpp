// The trainer's machinery with a cheap deterministic evaluator: a fixed seed gives an identical run, resuming
// a checkpoint equals an uninterrupted run, the cache prevents re-evaluation, and segmented early stops skip
// the remaining segments.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include <unistd.h>

#include "gitstar/planner/heuristic/Builtins.h"
#include "gitstar/planner/rgp/Checkpoint.h"
#include "gitstar/planner/rgp/FitnessFunction.h"
#include "gitstar/planner/rgp/Json.h"
#include "gitstar/planner/rgp/Trainer.h"

namespace
{
    using namespace gitstar::rgp;
    namespace h = gitstar::heuristic;

    /** Metrics that are a fixed function of (heuristic, problem, seeds): a stand-in for planners. Heuristics
        reading g_t are made faster than the baseline, others slower, so selection has something to find. It
        records every job it receives. */
    class FakeEvaluator : public Evaluator
    {
    public:
        std::vector<EvaluationOutcome> evaluate(const std::vector<EvaluationJob> &jobs) override
        {
            std::vector<EvaluationOutcome> outcomes;
            for (const EvaluationJob &job : jobs)
            {
                ++jobsPerKey[job.heuristic + "|" + job.problem.label + "|" + std::to_string(job.seeds.size())];
                ++batchJobs;
                EvaluationOutcome outcome;
                // Heuristics reading w_t "crash", to exercise the failure penalty.
                outcome.ok = job.heuristic.find("w_t") == std::string::npos;
                if (!outcome.ok)
                {
                    outcome.error = "simulated crash";
                }
                outcome.metrics.runs = job.seeds.size();
                const double problemFactor = 1.0 + 0.1 * static_cast<double>(job.problem.spec.dimension);
                double speed = 1.0;
                if (!job.heuristic.empty())
                {
                    const std::uint64_t hash = h::fnv1a64(job.heuristic + job.problem.label);
                    speed = 0.8 + 0.6 * static_cast<double>(hash % 1000u) / 1000.0;
                    if (job.heuristic.find("g_t") != std::string::npos)
                    {
                        speed *= 0.6;
                    }
                }
                for (const Metric metric : kAllMetrics)
                {
                    outcome.metrics[metric] = problemFactor * speed * (1.0 + static_cast<double>(metric) / 10.0);
                }
                outcome.metrics[Metric::SuccessRate] = std::min(1.0, 0.8 / speed);
                outcomes.push_back(outcome);
            }
            return outcomes;
        }

        std::string describe() const override { return "fake"; }

        std::map<std::string, int> jobsPerKey;
        std::size_t batchJobs{0u};
    };

    TrainingSet smallSet()
    {
        TrainingSet set;
        set.segments = TrainingSet::parseSegments("DW-R4,GE-R4;DW-R8");
        set.validation = TrainingSet::parseSegments("RR-R4#3").front().problems;
        return set;
    }

    TrainerOptions smallOptions(std::size_t generations)
    {
        TrainerOptions options;
        options.population = 16u;
        options.generations = generations;
        options.seed = 12345u;
        options.runs = 3u;
        options.finalistRuns = 5u;
        options.finalistCount = 2u;
        return options;
    }

    /** Everything observable about a finished run, as JSON text. */
    std::string fingerprint(const Trainer &trainer, const TrainingResult &result)
    {
        Checkpoint checkpoint{trainer.options(), trainer.trainingSet(), trainer.state()};
        nlohmann::json json = checkpoint.toJson();
        json.erase("options");  // generations may differ between a resumed and a straight run
        for (nlohmann::json &row : json["history"])
        {
            row.erase("seconds");
        }
        json["winner"] = result.best.toString();
        json["winner_fitness"] = result.finalist.fitness;
        return json.dump();
    }

    TEST(RgpTrainer, FixedSeedGivesAnIdenticalRun)
    {
        FakeEvaluator first;
        FakeEvaluator second;
        Trainer a(smallOptions(4u), smallSet(), first);
        Trainer b(smallOptions(4u), smallSet(), second);
        const TrainingResult resultA = a.run();
        const TrainingResult resultB = b.run();
        EXPECT_EQ(fingerprint(a, resultA), fingerprint(b, resultB));
        EXPECT_EQ(a.state().history.size(), 4u);

        TrainerOptions other = smallOptions(4u);
        other.seed = 54321u;
        FakeEvaluator third;
        Trainer c(other, smallSet(), third);
        const TrainingResult resultC = c.run();
        EXPECT_NE(fingerprint(a, resultA), fingerprint(c, resultC));
    }

    TEST(RgpTrainer, EvolutionImprovesOnTheFakeLandscapeAndSeedsAreFirst)
    {
        FakeEvaluator evaluator;
        Trainer trainer(smallOptions(5u), smallSet(), evaluator);
        std::vector<GenerationStats> seen;
        trainer.onGeneration([&seen](const GenerationStats &stats, const TrainerState &) { seen.push_back(stats); });
        const TrainingResult result = trainer.run();
        ASSERT_EQ(seen.size(), 5u);
        // Elitism: the best training fitness never gets worse.
        for (std::size_t g = 1u; g < seen.size(); ++g)
        {
            EXPECT_LE(seen[g].trainMin, seen[g - 1u].trainMin);
        }
        EXPECT_LT(result.finalist.fitness, 800.0);
        EXPECT_NE(result.best.toString().find("g_t"), std::string::npos);
        ASSERT_EQ(result.references.size(), 2u);
        EXPECT_EQ(result.references[0].heuristic, h::builtinHeuristicText("eit").value());
        ASSERT_TRUE(result.validation.has_value());
        EXPECT_FALSE(std::isnan(seen.back().validationMin));
    }

    TEST(RgpTrainer, OffspringAreKeptDistinct)
    {
        auto distinctInLastGeneration = [](std::size_t attempts)
        {
            TrainerOptions options = smallOptions(6u);
            options.uniqueOffspringAttempts = attempts;
            FakeEvaluator evaluator;
            Trainer trainer(options, smallSet(), evaluator);
            trainer.run();
            std::set<std::string> texts;
            for (const Individual &individual : trainer.state().population)
            {
                texts.insert(individual.heuristic.toString());
            }
            return texts.size();
        };
        // With retries nearly every slot holds a different heuristic; without them copies of the best spread.
        EXPECT_GE(distinctInLastGeneration(10u), 15u);
        EXPECT_LT(distinctInLastGeneration(1u), distinctInLastGeneration(10u));
    }

    TEST(RgpTrainer, ResumeEqualsAnUninterruptedRun)
    {
        const std::filesystem::path directory =
            std::filesystem::temp_directory_path() / ("rgp_resume_" + std::to_string(::getpid()));
        std::filesystem::remove_all(directory);

        FakeEvaluator straightEvaluator;
        Trainer straight(smallOptions(5u), smallSet(), straightEvaluator);
        const TrainingResult straightResult = straight.run();

        // An interrupted run: stops after generation index 2, written to disk like gitstar-train does.
        FakeEvaluator firstEvaluator;
        Trainer interrupted(smallOptions(3u), smallSet(), firstEvaluator);
        interrupted.onGeneration(
            [&](const GenerationStats &stats, const TrainerState &state)
            {
                Checkpoint{interrupted.options(), interrupted.trainingSet(), state}.save(
                    (directory / "checkpoints" / checkpointFileName(stats.generation)).string());
            });
        interrupted.run();

        const std::string path = latestCheckpoint(directory.string());
        EXPECT_EQ(std::filesystem::path(path).filename().string(), "generation_002.json");
        Checkpoint checkpoint = Checkpoint::load(path);
        TrainerOptions options = checkpoint.options;
        options.generations = 5u;
        FakeEvaluator resumedEvaluator;
        Trainer resumed(options, checkpoint.trainingSet, resumedEvaluator);
        resumed.resume(std::move(checkpoint.state));
        const TrainingResult resumedResult = resumed.run();

        EXPECT_EQ(fingerprint(straight, straightResult), fingerprint(resumed, resumedResult));
        std::filesystem::remove_all(directory);
    }

    TEST(RgpTrainer, CheckpointRoundTripsExactly)
    {
        FakeEvaluator evaluator;
        Trainer trainer(smallOptions(2u), smallSet(), evaluator);
        trainer.run();
        const Checkpoint checkpoint{trainer.options(), trainer.trainingSet(), trainer.state()};
        const nlohmann::json once = checkpoint.toJson();
        const nlohmann::json twice = Checkpoint::fromJson(nlohmann::json::parse(once.dump())).toJson();
        EXPECT_EQ(once.dump(), twice.dump());
        EXPECT_FALSE(once.at("fitness_cache").empty());
        EXPECT_FALSE(once.at("baselines").empty());
    }

    TEST(RgpTrainer, InfinityAndNanSurviveJson)
    {
        const double inf = std::numeric_limits<double>::infinity();
        EXPECT_EQ(numberFromJson(numberToJson(inf)), inf);
        EXPECT_EQ(numberFromJson(numberToJson(-inf)), -inf);
        EXPECT_TRUE(std::isnan(numberFromJson(numberToJson(std::nan("")))));
        const double awkward = 0.1 + 0.2;
        EXPECT_EQ(numberFromJson(nlohmann::json::parse(numberToJson(awkward).dump())), awkward);
        EXPECT_THROW(numberFromJson("fast"), std::invalid_argument);
    }

    TEST(RgpFitnessFunction, CachePreventsReEvaluation)
    {
        FakeEvaluator evaluator;
        FitnessCache cache;
        BaselineCache baselines;
        FitnessFunction function(FitnessFunction::Options(), evaluator, cache, baselines);
        const EvaluationContext context{"train", smallSet().segments, seedRange(1u, 3u), false};
        const h::Heuristic a = h::Heuristic::parse("g_t + h_s");
        const h::Heuristic b = h::Heuristic::parse("(h_s, e_s)");
        // Duplicates within a batch are evaluated once...
        const std::vector<Evaluation> first = function.evaluate({a, b, a, a}, context);
        EXPECT_EQ(function.evaluatedCount(), 2u);
        EXPECT_EQ(first[0].fitness, first[2].fitness);
        // ...and nothing is re-run later, also not the baselines.
        const std::size_t jobsBefore = evaluator.batchJobs;
        const std::vector<Evaluation> second = function.evaluate({b, a}, context);
        EXPECT_EQ(evaluator.batchJobs, jobsBefore);
        EXPECT_EQ(function.evaluatedCount(), 2u);
        EXPECT_EQ(second[0].fitness, first[1].fitness);
        for (const auto &[key, count] : evaluator.jobsPerKey)
        {
            EXPECT_EQ(count, 1) << key;
        }
        // Three problems: three baseline jobs and three per distinct heuristic.
        EXPECT_EQ(evaluator.batchJobs, 9u);
        // A different run count is a different measurement.
        function.evaluate({a}, {"train", smallSet().segments, seedRange(1u, 4u), false});
        EXPECT_EQ(function.evaluatedCount(), 3u);
    }

    TEST(RgpFitnessFunction, FitnessIsTheRewardOverProblems)
    {
        FakeEvaluator evaluator;
        FitnessCache cache;
        BaselineCache baselines;
        FitnessFunction function(FitnessFunction::Options(), evaluator, cache, baselines);
        const EvaluationContext context{"train", smallSet().segments, seedRange(1u, 3u), false};
        const h::Heuristic candidate = h::Heuristic::parse("g_t * 2");
        const Evaluation evaluation = function.evaluate({candidate}, context).front();
        ASSERT_EQ(evaluation.status, EvaluationStatus::Complete);
        ASSERT_EQ(evaluation.problems.size(), 3u);
        std::vector<double> scores;
        for (const ProblemResult &problem : evaluation.problems)
        {
            const PerformanceMetrics eit = function.baseline(problemFromLabel(problem.label), seedRange(1u, 3u));
            EXPECT_EQ(problem.score.total, scoreProblem(problem.metrics, eit, RewardParameters()).total);
            scores.push_back(problem.score.total);
        }
        EXPECT_DOUBLE_EQ(evaluation.fitness, fitness(scores, candidate.nodeCount(), RewardParameters()));
    }

    TEST(RgpFitnessFunction, SegmentedEarlyStopSkipsLaterSegmentsAndFailuresArePenalised)
    {
        FakeEvaluator evaluator;
        FitnessCache cache;
        BaselineCache baselines;
        FitnessFunction::Options options;
        options.penalty.margin = -1000.0;  // every running fitness is "too bad": stop after the first segment
        FitnessFunction function(options, evaluator, cache, baselines);
        const EvaluationContext context{"train", smallSet().segments, seedRange(1u, 2u), true};
        const h::Heuristic slow = h::Heuristic::parse("h_s + e_s");
        const std::vector<Evaluation> results = function.evaluate({slow}, context);
        EXPECT_EQ(results[0].status, EvaluationStatus::StoppedEarly);
        EXPECT_EQ(results[0].segmentsEvaluated, 1u);
        EXPECT_EQ(results[0].problems.size(), 2u);
        EXPECT_GE(results[0].fitness, options.penalty.penaltyFloor);
        EXPECT_EQ(evaluator.jobsPerKey.count(slow.toString() + "|DW-R8|2"), 0u);

        FitnessFunction lenient(FitnessFunction::Options(), evaluator, cache, baselines);
        const h::Heuristic crashing = h::Heuristic::parse("w_t + g_t");
        const Evaluation failed = lenient.evaluate({crashing}, context).front();
        EXPECT_EQ(failed.status, EvaluationStatus::Failed);
        EXPECT_EQ(failed.fitness, FitnessFunction::Options().penalty.failurePenalty);
        EXPECT_NE(failed.error.find("simulated crash"), std::string::npos);
        // A failure ends the evaluation: the second segment is never run.
        EXPECT_EQ(evaluator.jobsPerKey.count(crashing.toString() + "|DW-R8|2"), 0u);
    }
}  // namespace
