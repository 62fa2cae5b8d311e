// Two threads checking on one shared scene snapshot (one FclGeometry, one KinematicChain) give exactly the
// answers of serial checking. Run under ThreadSanitizer with -DGITSTAR_SANITIZE=thread.
#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "gitstar/planner/robot/BuiltinArm.h"
#include "gitstar/planner/robot/ChainCollisionChecker.h"
#include "gitstar/planner/scene/SceneProblem.h"

namespace
{
    using namespace gitstar;

    std::vector<std::vector<double>> samples(const robot::KinematicChain &chain, std::size_t count)
    {
        std::mt19937 rng(9);
        std::vector<std::vector<double>> result(count, std::vector<double>(chain.variableCount()));
        for (auto &q : result)
        {
            for (std::size_t j = 0; j < q.size(); ++j)
            {
                q[j] = std::uniform_real_distribution<double>(chain.lowerBounds()[j], chain.upperBounds()[j])(rng);
            }
        }
        return result;
    }

    std::vector<char> checkAll(const robot::KinematicChainPtr &chain, const scene::FclGeometryPtr &geometry,
                               const std::vector<std::vector<double>> &qs)
    {
        robot::ChainCollisionChecker checker(chain, geometry);  // each worker owns its checker
        std::vector<char> answers;
        for (const auto &q : qs)
        {
            answers.push_back(checker.isCollisionFree(q.data()) ? 1 : 0);
        }
        return answers;
    }

    TEST(SceneConcurrency, TwoThreadsOnOneSnapshotMatchSerial)
    {
        const auto problem = std::dynamic_pointer_cast<const scene::SceneProblem>(scene::makeSceneProblem("kitchen"));
        const scene::FclGeometryPtr geometry = problem->geometry();  // includes a mesh BVH and an octree
        robot::ChainOptions options;
        options.allowedCollisions = robot::builtinArmAllowedCollisions();
        const auto chain = robot::KinematicChain::fromUrdf(robot::builtinArmUrdf(), options);
        const auto qs = samples(*chain, 3000);

        const std::vector<char> serial = checkAll(chain, geometry, qs);
        std::vector<char> first, second;
        std::thread a([&] { first = checkAll(chain, geometry, qs); });
        std::thread b([&] { second = checkAll(chain, geometry, qs); });
        a.join();
        b.join();
        EXPECT_EQ(first, serial);
        EXPECT_EQ(second, serial);
        const auto valid = std::count(serial.begin(), serial.end(), 1);
        EXPECT_GT(valid, 100);
        EXPECT_LT(valid, 2900);
    }

    TEST(SceneConcurrency, SetupsFromOneProblemPlanIndependently)
    {
        // Problem::makeSetup() hands each thread its own validity checker.
        const auto problem = scene::makeSceneProblem("cup_placement");
        std::vector<ompl::geometric::SimpleSetupPtr> setups = {problem->makeSetup(), problem->makeSetup()};
        EXPECT_NE(setups[0]->getStateValidityChecker(), setups[1]->getStateValidityChecker());
        const auto qs = samples(*robot::KinematicChain::fromUrdf(robot::builtinArmUrdf()), 500);
        std::vector<std::vector<char>> answers(2);
        std::vector<std::thread> threads;
        for (int t = 0; t < 2; ++t)
        {
            threads.emplace_back(
                [&, t]
                {
                    const auto si = setups[static_cast<std::size_t>(t)]->getSpaceInformation();
                    ompl::base::ScopedState<> state(si->getStateSpace());
                    for (const auto &q : qs)
                    {
                        for (std::size_t j = 0; j < q.size(); ++j)
                        {
                            state[j] = q[j];
                        }
                        answers[static_cast<std::size_t>(t)].push_back(si->isValid(state.get()) ? 1 : 0);
                    }
                });
        }
        for (auto &thread : threads)
        {
            thread.join();
        }
        EXPECT_EQ(answers[0], answers[1]);
    }
}  // namespace
