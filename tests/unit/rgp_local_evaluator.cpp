// The local evaluator with the real planners: jobs run over worker threads, outcomes come back in job order,
// and a bad job fails alone instead of throwing.

#include <gtest/gtest.h>

#include "gitstar/planner/bench/PlannerFactory.h"
#include "gitstar/planner/rgp/FitnessFunction.h"
#include "gitstar/planner/rgp/LocalEvaluator.h"

namespace
{
    using namespace gitstar::rgp;

    TEST(RgpLocalEvaluator, NamesCandidatesSoThatPlannerFactoryAcceptsThem)
    {
        const ProblemEntry problem = problemFromLabel("DW-R4");
        EXPECT_EQ(LocalEvaluator::plannerName({"eitstar", "", problem, {1u}}), "eitstar");
        EXPECT_EQ(LocalEvaluator::plannerName({"gitstar", "g_t + h_s", problem, {1u}}), "gitstar:g_t + h_s");
        // A lone terminal would be taken for a built-in name or a file.
        EXPECT_EQ(LocalEvaluator::plannerName({"gitstar", "h_t", problem, {1u}}), "gitstar:(h_t)");
        if (gitstar::PlannerFactory::isKnown("gitstar:paper"))
        {
            EXPECT_TRUE(
                gitstar::PlannerFactory::isKnown(LocalEvaluator::plannerName({"gitstar", "h_t", problem, {1u}})));
            EXPECT_TRUE(gitstar::PlannerFactory::isKnown(
                LocalEvaluator::plannerName({"gitstar", "(h_s + c_st, e_s)", problem, {1u}})));
        }
    }

    TEST(RgpLocalEvaluator, RunsJobsInParallelAndReportsFailuresPerJob)
    {
        if (!gitstar::PlannerFactory::isKnown("eitstar") || !gitstar::PlannerFactory::isKnown("gitstar:paper"))
        {
            GTEST_SKIP() << "PlannerFactory does not know eitstar and gitstar";
        }
        LocalEvaluator::Options options;
        options.workers = 2u;
        LocalEvaluator evaluator(options);
        const ProblemEntry problem = problemFromLabel("DW-R4@0.05");
        const std::vector<EvaluationJob> jobs{{"eitstar", "", problem, seedRange(1u, 2u)},
                                              {"no_such_planner", "", problem, seedRange(1u, 2u)},
                                              {"gitstar", "h_t", problem, seedRange(1u, 3u)}};
        const std::vector<EvaluationOutcome> outcomes = evaluator.evaluate(jobs);
        ASSERT_EQ(outcomes.size(), 3u);
        EXPECT_TRUE(outcomes[0].ok) << outcomes[0].error;
        EXPECT_EQ(outcomes[0].metrics.runs, 2u);
        EXPECT_FALSE(outcomes[1].ok);
        EXPECT_NE(outcomes[1].error.find("no_such_planner"), std::string::npos);
        EXPECT_TRUE(outcomes[2].ok) << outcomes[2].error;
        EXPECT_EQ(outcomes[2].metrics.runs, 3u);
        for (const EvaluationOutcome &outcome : {outcomes[0], outcomes[2]})
        {
            const double success = outcome.metrics[Metric::SuccessRate];
            EXPECT_GE(success, 0.0);
            EXPECT_LE(success, 1.0);
            // Failed runs are infinite, successful ones finite: min <= median <= max either way.
            EXPECT_LE(outcome.metrics[Metric::InitialTimeMin], outcome.metrics[Metric::InitialTimeMedian]);
            EXPECT_LE(outcome.metrics[Metric::InitialTimeMedian], outcome.metrics[Metric::InitialTimeMax]);
        }
        EXPECT_EQ(evaluator.describe(), "local, 2 worker threads");
    }
}  // namespace
