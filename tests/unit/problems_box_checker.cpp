// The bucketed BoxWorld check against a naive reference: every box tested in turn, no early exits.

#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "gitstar/planner/problems/BoxProblem.h"
#include "gitstar/planner/problems/BoxValidityChecker.h"
#include "gitstar/planner/problems/PortableRandom.h"
#include "gitstar/planner/problems/Problem.h"

namespace
{
    using namespace gitstar::problems;

    /** Ours; builtinProblemNames() also lists robot scenes, which have their own tests. */
    std::vector<std::string> hypercubeProblemNames()
    {
        return {"dividing_walls", "random_rectangles", "random_rectangles_pdt", "goal_enclosure",
                "goal_enclosure_wide"};
    }

    bool naiveIsValid(const BoxWorld &world, const std::vector<double> &x)
    {
        bool inBounds = true;
        for (unsigned int d = 0u; d < world.dimension(); ++d)
        {
            inBounds = inBounds && x[d] >= world.lowerBounds()[d] && x[d] <= world.upperBounds()[d];
        }
        bool inObstacle = false;
        for (std::size_t i = 0u; i < world.obstacleCount(); ++i)
        {
            inObstacle = inObstacle || world.obstacle(i).contains(x);
        }
        bool inAntiObstacle = false;
        for (std::size_t i = 0u; i < world.antiObstacleCount(); ++i)
        {
            inAntiObstacle = inAntiObstacle || world.antiObstacle(i).contains(x);
        }
        return inBounds && (inAntiObstacle || !inObstacle);
    }

    /** Compares on random points (some outside the bounds) and on points exactly on box faces. */
    void expectSameAsNaive(const BoxWorld &world, unsigned int seed)
    {
        const unsigned int n = world.dimension();
        PortableRandom random({seed, n});
        std::vector<double> x(n);
        int invalid = 0;
        for (int i = 0; i < 20000; ++i)
        {
            for (double &v : x)
            {
                v = random.uniform(-0.1, 1.1);
            }
            const bool expected = naiveIsValid(world, x);
            ASSERT_EQ(world.isValid(x.data()), expected) << "random point " << i << " R^" << n;
            invalid += expected ? 0 : 1;
        }
        EXPECT_GT(invalid, 0);
        // Faces: take a random point and snap one coordinate onto a face of a random box.
        const std::size_t boxes = world.obstacleCount() + world.antiObstacleCount();
        for (int i = 0; i < 5000 && boxes > 0u; ++i)
        {
            const auto which = static_cast<std::size_t>(random.uniform01() * static_cast<double>(boxes));
            const AlignedBox box = which < world.obstacleCount() ? world.obstacle(which)
                                                                 : world.antiObstacle(which - world.obstacleCount());
            for (unsigned int d = 0u; d < n; ++d)
            {
                x[d] = random.uniform(box.lower[d], box.upper[d]);
            }
            const auto axis = static_cast<unsigned int>(random.uniform01() * n);
            x[axis] = random.uniform01() < 0.5 ? box.lower[axis] : box.upper[axis];
            ASSERT_EQ(world.isValid(x.data()), naiveIsValid(world, x)) << "face point " << i << " R^" << n;
        }
    }
}  // namespace

TEST(ProblemsBoxChecker, MatchesNaiveReferenceOnEveryProblem)
{
    for (const std::string &name : hypercubeProblemNames())
    {
        for (unsigned int n : {2u, 3u, 4u, 8u, 16u})
        {
            ProblemSpec spec;
            spec.name = name;
            spec.dimension = n;
            const auto problem = std::dynamic_pointer_cast<const BoxProblem>(makeProblem(spec));
            ASSERT_TRUE(problem);
            SCOPED_TRACE(problem->label());
            expectSameAsNaive(problem->world(), 11u);
        }
    }
}

TEST(ProblemsBoxChecker, BoxesOutsideTheBoundsAndOverlappingAntiObstacles)
{
    BoxWorld world = BoxWorld::unitHypercube(4u);
    world.addObstacle(AlignedBox::fromCentre({1.2, 0.5, 0.5, 0.5}, {0.1, 0.2, 0.2, 0.2}));
    world.addObstacle(AlignedBox::fromCentre({-0.3, 0.5, 0.5, 0.5}, {0.2, 3.0, 3.0, 3.0}));
    world.addObstacle(AlignedBox::fromCentre({0.5, 0.5, 0.5, 0.5}, {3.0, 3.0, 3.0, 0.3}));
    world.addAntiObstacle(AlignedBox::fromCentre({0.5, 0.5, 0.5, 0.5}, {0.2, 0.2, 0.2, 0.2}));
    world.addAntiObstacle(AlignedBox::fromCentre({0.5, 0.5, 0.5, 0.5}, {0.1, 3.0, 0.1, 3.0}));
    expectSameAsNaive(world, 5u);

    const std::vector<double> outside{1.2, 0.5, 0.5, 0.5};
    EXPECT_TRUE(world.isInsideObstacle(outside.data()));
    EXPECT_FALSE(world.isValid(outside.data()));
    const std::vector<double> carved{0.5, 0.5, 0.5, 0.5};
    EXPECT_TRUE(world.isInsideObstacle(carved.data()));
    EXPECT_TRUE(world.isValid(carved.data()));
}

TEST(ProblemsBoxChecker, OmplCheckerAgreesWithRawCheck)
{
    ProblemSpec spec;
    spec.name = "random_rectangles";
    spec.dimension = 4u;
    const auto problem = std::dynamic_pointer_cast<const BoxProblem>(makeProblem(spec));
    ASSERT_TRUE(problem);
    const auto setup = problem->makeSetup();
    const auto si = setup->getSpaceInformation();
    ompl::base::ScopedState<ompl::base::RealVectorStateSpace> state(si->getStateSpace());
    PortableRandom random({3u});
    for (int i = 0; i < 2000; ++i)
    {
        for (unsigned int d = 0u; d < 4u; ++d)
        {
            state[d] = random.uniform01();
        }
        EXPECT_EQ(si->isValid(state.get()), problem->world().isValid(state->values));
    }
}
