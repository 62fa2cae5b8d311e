// Identical seeds give identical solution-cost sequences. ompl::RNG::setSeed works only before the first random
// number of a process, so every run happens in a fresh child process that seeds first. The runs stop after a
// fixed number of termination-condition polls, not after a time, so that they do identical work.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <vector>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "eitstar_fixtures.h"
#include "eitstar_test_planners.h"
#include "gitstar/planner/EITstar.h"

namespace
{
    enum class Configuration
    {
        EitStar,
        InjectedEitObjects,
        InjectedEitObjectsWithFeatures
    };

    ompl::base::PlannerPtr makePlanner(Configuration configuration, const ompl::base::SpaceInformationPtr &si)
    {
        using namespace gitstar;
        switch (configuration)
        {
            case Configuration::EitStar:
                return std::make_shared<EITstar>(si);
            case Configuration::InjectedEitObjects:
                return std::make_shared<eitstar_test::InjectedPlanner>(si, std::make_unique<informed::EitReverseKey>(),
                                                                       std::make_unique<informed::EitForwardPolicy>(),
                                                                       nullptr);
            case Configuration::InjectedEitObjectsWithFeatures:
                return std::make_shared<eitstar_test::InjectedPlanner>(
                    si, std::make_unique<informed::EitReverseKey>(), std::make_unique<informed::EitForwardPolicy>(),
                    std::make_shared<eitstar_test::CountingFeatures>());
        }
        return nullptr;
    }

    /** Runs a planner on Dividing Walls in a child seeded with `seed`; returns its reported costs. */
    std::vector<double> costSequence(std::uint_fast32_t seed, unsigned int dimension,
                                     Configuration configuration = Configuration::EitStar)
    {
        int fds[2];
        if (pipe(fds) != 0)
        {
            ADD_FAILURE() << "pipe";
            return {};
        }
        const pid_t child = fork();
        if (child == 0)
        {
            close(fds[0]);
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            ompl::RNG::setSeed(seed);
            auto setup = gitstar::eitstar_test::makeSetup(gitstar::eitstar_test::dividingWalls(dimension), 1e-4);
            auto planner = makePlanner(configuration, setup->getSpaceInformation());
            setup->setPlanner(planner);
            setup->setup();
            std::vector<double> costs;
            setup->getProblemDefinition()->setIntermediateSolutionCallback(
                [&costs](const ompl::base::Planner *, const std::vector<const ompl::base::State *> &,
                         const ompl::base::Cost cost) { costs.push_back(cost.value()); });
            unsigned long polls = 0u;
            setup->solve(ompl::base::PlannerTerminationCondition([&polls] { return ++polls > 200000u; }));
            const auto bytes = static_cast<ssize_t>(costs.size() * sizeof(double));
            const bool written = write(fds[1], costs.data(), static_cast<std::size_t>(bytes)) == bytes;
            close(fds[1]);
            _exit(written ? 0 : 1);
        }
        close(fds[1]);
        std::vector<double> costs;
        double value = 0.0;
        while (read(fds[0], &value, sizeof(value)) == static_cast<ssize_t>(sizeof(value)))
        {
            costs.push_back(value);
        }
        close(fds[0]);
        int status = 0;
        waitpid(child, &status, 0);
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
        return costs;
    }
}  // namespace

TEST(EitstarDeterminism, IdenticalSeedsGiveIdenticalCostSequences)
{
    const auto first = costSequence(42u, 4u);
    const auto second = costSequence(42u, 4u);
    ASSERT_GE(first.size(), 2u);
    EXPECT_EQ(first, second);
    // Sanity check that the comparison can fail: another seed takes another course.
    EXPECT_NE(costSequence(43u, 4u), first);
}

TEST(EitstarDeterminism, TheEngineWithEitObjectsIsEitStar)
{
    // The same engine configured by injection behaves exactly like EITstar, with or without (unread) features.
    const auto reference = costSequence(7u, 4u);
    ASSERT_GE(reference.size(), 2u);
    EXPECT_EQ(costSequence(7u, 4u, Configuration::InjectedEitObjects), reference);
    EXPECT_EQ(costSequence(7u, 4u, Configuration::InjectedEitObjectsWithFeatures), reference);
}
