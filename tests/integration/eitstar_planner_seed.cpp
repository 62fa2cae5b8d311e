// The planners' own `seed` parameter makes a run reproducible inside one long-running process, with other
// planners running on other threads, which the process-wide ompl::RNG::setSeed cannot do. Runs stop after a
// fixed number of termination-condition polls, not after a time, so that they do identical work.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include <ompl/util/Console.h>

#include "eitstar_fixtures.h"
#include "gitstar/planner/EITstar.h"
#include "gitstar/planner/GITstar.h"

namespace
{
    constexpr unsigned long kPolls = 100000u;

    ompl::base::PlannerPtr makePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si)
    {
        if (name == "gitstar")
        {
            return std::make_shared<gitstar::GITstar>(si);
        }
        return std::make_shared<gitstar::EITstar>(si);
    }

    /** Costs of the solutions `runs` consecutive solves of one planner instance report (cleared in between). */
    std::vector<std::vector<double>> costSequences(const std::string &name, unsigned int seed, unsigned int runs = 1u)
    {
        auto setup = gitstar::eitstar_test::makeSetup(gitstar::eitstar_test::dividingWalls(4u), 1e-3);
        auto planner = makePlanner(name, setup->getSpaceInformation());
        planner->params().setParam("seed", std::to_string(seed));
        setup->setPlanner(planner);
        setup->setup();
        std::vector<std::vector<double>> sequences;
        for (unsigned int run = 0; run < runs; ++run)
        {
            std::vector<double> costs;
            setup->getProblemDefinition()->setIntermediateSolutionCallback(
                [&costs](const ompl::base::Planner *, const std::vector<const ompl::base::State *> &,
                         const ompl::base::Cost cost) { costs.push_back(cost.value()); });
            unsigned long polls = 0u;
            setup->solve(ompl::base::PlannerTerminationCondition([&polls] { return ++polls > kPolls; }));
            sequences.push_back(costs);
            setup->clear();
        }
        return sequences;
    }

    class PlannerSeed : public ::testing::TestWithParam<std::string>
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); }
    };
}  // namespace

TEST_P(PlannerSeed, TheSameSeedRepeatsInOneProcessAndOnAReusedPlanner)
{
    const auto first = costSequences(GetParam(), 1234u, 2u);
    ASSERT_GE(first[0].size(), 2u);
    EXPECT_EQ(first[1], first[0]) << "a cleared planner repeats its seeded run";
    const auto again = costSequences(GetParam(), 1234u);
    EXPECT_EQ(again[0], first[0]) << "a new planner with the same seed repeats it";
    // The comparison can fail: another seed takes another course.
    EXPECT_NE(costSequences(GetParam(), 1235u)[0], first[0]);
}

TEST_P(PlannerSeed, ConcurrentPlannersDoNotDisturbASeededRun)
{
    const auto reference = costSequences(GetParam(), 99u)[0];
    ASSERT_GE(reference.size(), 2u);
    std::vector<std::vector<double>> seeded(2);
    std::vector<std::thread> threads;
    // Two seeded runs alongside two unseeded ones, which draw from OMPL's process-wide generator meanwhile.
    threads.emplace_back([&] { seeded[0] = costSequences(GetParam(), 99u)[0]; });
    threads.emplace_back([&] { costSequences(GetParam(), 0u); });
    threads.emplace_back([&] { seeded[1] = costSequences(GetParam(), 99u)[0]; });
    threads.emplace_back([&] { costSequences(GetParam(), 0u); });
    for (auto &thread : threads)
    {
        thread.join();
    }
    EXPECT_EQ(seeded[0], reference);
    EXPECT_EQ(seeded[1], reference);
}

INSTANTIATE_TEST_SUITE_P(OurPlanners, PlannerSeed, ::testing::Values("eitstar", "gitstar"));
