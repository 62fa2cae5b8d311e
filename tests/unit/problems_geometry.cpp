// Geometry of the benchmark problems: the walls, gaps, shells and openings are where benchmark-problems.md puts
// them, Random Rectangles is deterministic, and makeProblem validates its fields.

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "gitstar/planner/problems/BoxProblem.h"
#include "gitstar/planner/problems/ExactConnectivityCheck.h"
#include "gitstar/planner/problems/Problem.h"
#include "gitstar/planner/problems/RandomRectangles.h"

namespace
{
    using namespace gitstar::problems;

    /** Ours; builtinProblemNames() also lists robot scenes, which have their own tests. */
    std::vector<std::string> hypercubeProblemNames()
    {
        return {"dividing_walls", "random_rectangles", "random_rectangles_pdt", "goal_enclosure",
                "goal_enclosure_wide"};
    }

    std::shared_ptr<const BoxProblem> boxProblem(const std::string &name, unsigned int n, unsigned int instance = 1u)
    {
        ProblemSpec spec;
        spec.name = name;
        spec.dimension = n;
        spec.instance = instance;
        auto problem = std::dynamic_pointer_cast<const BoxProblem>(makeProblem(spec));
        if (!problem)
        {
            throw std::logic_error("not a BoxProblem: " + name);
        }
        return problem;
    }

    /** (x0, x1, 0.5, 0.5, ...) in R^n. */
    std::vector<double> point(unsigned int n, double x0, double x1)
    {
        std::vector<double> x(n, 0.5);
        x[0] = x0;
        x[1] = x1;
        return x;
    }

    std::string messageOf(const ProblemSpec &spec)
    {
        try
        {
            makeProblem(spec);
        }
        catch (const std::invalid_argument &error)
        {
            return error.what();
        }
        return "";
    }
}  // namespace

TEST(ProblemsGeometry, DividingWallsStartGoalWallsAndGaps)
{
    for (unsigned int n : {2u, 4u, 8u})
    {
        const auto problem = boxProblem("dividing_walls", n);
        const BoxWorld &world = problem->world();
        EXPECT_TRUE(world.isValid(problem->start().data()));
        EXPECT_TRUE(world.isValid(problem->goal().data()));
        EXPECT_DOUBLE_EQ(problem->start()[0], 0.05);
        EXPECT_DOUBLE_EQ(problem->goal()[0], 0.95);

        // Inside each wall, away from the gaps: invalid. x1 = 0.5 lies between the gaps at 3/7 and 4/7.
        for (double wall : {0.25, 0.5, 0.75})
        {
            EXPECT_FALSE(world.isValid(point(n, wall, 0.5).data())) << "wall " << wall << " R^" << n;
        }
        // Wall faces are inclusive; just outside them is free.
        EXPECT_FALSE(world.isValid(point(n, 0.225, 0.5).data()));
        EXPECT_TRUE(world.isValid(point(n, 0.224, 0.5).data()));
        EXPECT_FALSE(world.isValid(point(n, 0.45, 0.5).data()));
        EXPECT_TRUE(world.isValid(point(n, 0.449, 0.5).data()));
        // Every gap cuts through every wall.
        const double widths[] = {0.05, 0.03, 0.01, 0.01, 0.03, 0.05};
        for (int k = 1; k <= 6; ++k)
        {
            const double centre = k / 7.0;
            for (double wall : {0.25, 0.5, 0.75})
            {
                EXPECT_TRUE(world.isValid(point(n, wall, centre).data())) << "gap " << k << " wall " << wall;
                EXPECT_TRUE(world.isValid(point(n, wall, centre + 0.49 * widths[k - 1]).data()));
                EXPECT_FALSE(world.isValid(point(n, wall, centre + 0.51 * widths[k - 1]).data()));
            }
        }
        // Between the walls everything is free, also off the gaps.
        EXPECT_TRUE(world.isValid(point(n, 0.35, 0.5).data()));
    }
}

TEST(ProblemsGeometry, GoalEnclosureShellBlocksTheStraightLineAndTheOpeningIsFree)
{
    for (unsigned int n : {2u, 4u, 8u})
    {
        const auto problem = boxProblem("goal_enclosure", n);
        const BoxWorld &world = problem->world();
        EXPECT_TRUE(world.isValid(problem->start().data()));
        EXPECT_TRUE(world.isValid(problem->goal().data()));
        EXPECT_DOUBLE_EQ(problem->start()[0], 0.3);
        EXPECT_DOUBLE_EQ(problem->goal()[0], 0.7);
        // The -x0 wall, x0 in [0.575, 0.6], lies on the straight line.
        EXPECT_FALSE(world.isValid(point(n, 0.59, 0.5).data()));
        EXPECT_FALSE(world.isValid(point(n, 0.575, 0.5).data()));
        EXPECT_TRUE(world.isValid(point(n, 0.574, 0.5).data()));
        // Side walls, x1 in [0.6, 0.625].
        EXPECT_FALSE(world.isValid(point(n, 0.7, 0.61).data()));
        // The opening on the +x0 face, x0 in [0.8, 0.825], 0.2 wide.
        EXPECT_TRUE(world.isValid(point(n, 0.81, 0.5).data()));
        EXPECT_TRUE(world.isValid(point(n, 0.8, 0.5).data()));
        EXPECT_TRUE(world.isValid(point(n, 0.825, 0.59).data()));
        EXPECT_FALSE(world.isValid(point(n, 0.81, 0.61).data()));
        EXPECT_TRUE(world.isValid(point(n, 0.83, 0.5).data()));

        const auto setup = problem->makeSetup();
        const auto si = setup->getSpaceInformation();
        ompl::base::ScopedState<ompl::base::RealVectorStateSpace> start(si->getStateSpace());
        ompl::base::ScopedState<ompl::base::RealVectorStateSpace> goal(si->getStateSpace());
        for (unsigned int d = 0u; d < n; ++d)
        {
            start[d] = problem->start()[d];
            goal[d] = problem->goal()[d];
        }
        EXPECT_FALSE(si->checkMotion(start.get(), goal.get()));
        // Entering straight through the opening works.
        ompl::base::ScopedState<ompl::base::RealVectorStateSpace> outside(goal);
        outside[0] = 0.9;
        EXPECT_TRUE(si->checkMotion(outside.get(), goal.get()));
    }
}

TEST(ProblemsGeometry, WideGoalEnclosureHasThickerWalls)
{
    const unsigned int n = 4u;
    const auto problem = boxProblem("goal_enclosure_wide", n);
    const BoxWorld &world = problem->world();
    EXPECT_DOUBLE_EQ(problem->start()[0], 0.1);
    EXPECT_DOUBLE_EQ(problem->goal()[0], 0.6);
    EXPECT_TRUE(world.isValid(problem->start().data()));
    EXPECT_TRUE(world.isValid(problem->goal().data()));
    EXPECT_FALSE(world.isValid(point(n, 0.45, 0.5).data()));
    EXPECT_FALSE(world.isValid(point(n, 0.6, 0.65).data()));
    EXPECT_TRUE(world.isValid(point(n, 0.75, 0.5).data()));
    EXPECT_FALSE(world.isValid(point(n, 0.75, 0.65).data()));
    EXPECT_TRUE(world.isValid(point(n, 0.39, 0.5).data()));
}

TEST(ProblemsGeometry, RandomRectanglesIsDeterministicAndKeepsStartAndGoalFree)
{
    for (const std::string name : {"random_rectangles", "random_rectangles_pdt"})
    {
        for (unsigned int n : {2u, 4u, 8u, 16u})
        {
            const auto first = boxProblem(name, n, 2u);
            const auto second = boxProblem(name, n, 2u);
            ASSERT_EQ(first->world().obstacleCount(), second->world().obstacleCount());
            EXPECT_EQ(first->world().obstacleCount(), name == "random_rectangles" ? 30u : 35u);
            for (std::size_t i = 0u; i < first->world().obstacleCount(); ++i)
            {
                EXPECT_EQ(first->world().obstacle(i).lower, second->world().obstacle(i).lower);
                EXPECT_EQ(first->world().obstacle(i).upper, second->world().obstacle(i).upper);
                EXPECT_FALSE(first->world().obstacle(i).contains(first->start()));
                EXPECT_FALSE(first->world().obstacle(i).contains(first->goal()));
            }
            EXPECT_EQ(first->start(), std::vector<double>(n, 0.4));
            EXPECT_EQ(first->goal(), std::vector<double>(n, 0.9));
            // Another instance is another layout.
            const auto other = boxProblem(name, n, 3u);
            EXPECT_NE(first->world().obstacle(0).lower, other->world().obstacle(0).lower);
        }
    }
}

TEST(ProblemsGeometry, RandomRectanglesLayoutIsPortable)
{
    // mt19937_64, seed_seq and our own [0, 1) mapping are bit-exact everywhere, so these digits must not change
    // with the platform or standard library. A change here means every published instance changed.
    const auto pdt = randomRectanglesLayout(RandomRectanglesVariant::Pdt, 4u, 1u);
    EXPECT_DOUBLE_EQ(pdt[0].lower[0], 0.51506912492950419);
    EXPECT_DOUBLE_EQ(pdt[0].upper[3], 0.079244757800729482);
    const auto paper = randomRectanglesLayout(RandomRectanglesVariant::Paper, 4u, 1u);
    EXPECT_DOUBLE_EQ(paper[0].lower[0], 0.71763126525731646);
    EXPECT_DOUBLE_EQ(paper[0].upper[3], 1.377836495092772);
}

TEST(ProblemsGeometry, RandomRectanglesInstancesAreSolvableSeeds)
{
    const unsigned int n = 4u;
    std::uint32_t previous = 0u;
    for (unsigned int k = 1u; k <= 5u; ++k)
    {
        const std::uint32_t seed = solvableRandomRectanglesSeed(RandomRectanglesVariant::Paper, n, k);
        EXPECT_GT(seed, previous);
        EXPECT_TRUE(isRandomRectanglesSeedSolvable(RandomRectanglesVariant::Paper, n, seed));
        previous = seed;
    }
}

TEST(ProblemsGeometry, ExactConnectivityCheckSeesAWallWithoutGaps)
{
    BoxWorld world = BoxWorld::unitHypercube(3u);
    world.addObstacle(AlignedBox::fromCentre({0.5, 0.5, 0.5}, {0.1, 3.0, 3.0}));
    ExactConnectivityCheck check(world);
    EXPECT_FALSE(check.connects({0.1, 0.5, 0.5}, {0.9, 0.5, 0.5}));
    EXPECT_TRUE(check.connects({0.1, 0.5, 0.5}, {0.1, 0.9, 0.1}));

    BoxWorld pillar = BoxWorld::unitHypercube(3u);
    pillar.addObstacle(AlignedBox::fromCentre({0.5, 0.5, 0.5}, {0.2, 0.2, 3.0}));
    EXPECT_TRUE(ExactConnectivityCheck(pillar).connects({0.1, 0.5, 0.5}, {0.9, 0.5, 0.5}));
    const double a[] = {0.1, 0.5, 0.5};
    const double b[] = {0.9, 0.5, 0.5};
    EXPECT_FALSE(ExactConnectivityCheck(pillar).isSegmentFree(a, b));
}

TEST(ProblemsGeometry, EveryProblemConstructsInDimensions2To16WithResolutionAndBudget)
{
    for (const std::string &name : hypercubeProblemNames())
    {
        for (unsigned int n : {2u, 4u, 8u, 16u})
        {
            ProblemSpec spec;
            spec.name = name;
            spec.dimension = n;
            spec.resolution = 1e-4;
            const ProblemPtr problem = makeProblem(spec);
            EXPECT_EQ(problem->name(), name);
            EXPECT_EQ(problem->dimension(), n);
            const auto setup = problem->makeSetup();
            const auto si = setup->getSpaceInformation();
            EXPECT_EQ(si->getStateDimension(), n);
            EXPECT_DOUBLE_EQ(si->getStateValidityCheckingResolution(), 1e-4);
            EXPECT_DOUBLE_EQ(si->getMaximumExtent(), std::sqrt(static_cast<double>(n)));
            EXPECT_TRUE(si->isSetup());
            const auto objective = setup->getProblemDefinition()->getOptimizationObjective();
            ASSERT_TRUE(objective);
            EXPECT_DOUBLE_EQ(objective->getCostThreshold().value(), 0.0);
            EXPECT_EQ(setup->getProblemDefinition()->getStartStateCount(), 1u);
            EXPECT_TRUE(si->isValid(setup->getProblemDefinition()->getStartState(0)));

            // Fresh, independent setups on every call.
            const auto another = problem->makeSetup();
            EXPECT_NE(setup.get(), another.get());
            EXPECT_NE(si.get(), another->getSpaceInformation().get());
        }
    }
}

TEST(ProblemsGeometry, DefaultResolutionAndPaperBudgets)
{
    ProblemSpec spec;
    EXPECT_DOUBLE_EQ(spec.resolution, 5e-6);
    const auto budget = [](const std::string &name, unsigned int n)
    {
        ProblemSpec s;
        s.name = name;
        s.dimension = n;
        return makeProblem(s)->defaultBudget();
    };
    EXPECT_DOUBLE_EQ(budget("dividing_walls", 4u), 0.3);
    EXPECT_DOUBLE_EQ(budget("dividing_walls", 8u), 0.6);
    EXPECT_DOUBLE_EQ(budget("dividing_walls", 16u), 2.0);
    EXPECT_DOUBLE_EQ(budget("random_rectangles", 4u), 0.2);
    EXPECT_DOUBLE_EQ(budget("random_rectangles_pdt", 8u), 1.5);
    EXPECT_DOUBLE_EQ(budget("goal_enclosure", 4u), 0.1);
    EXPECT_DOUBLE_EQ(budget("goal_enclosure_wide", 8u), 0.5);
    EXPECT_DOUBLE_EQ(budget("goal_enclosure", 16u), 2.0);
    // Other dimensions take the nearest paper dimension on a log scale.
    EXPECT_DOUBLE_EQ(budget("dividing_walls", 2u), 0.3);
    EXPECT_DOUBLE_EQ(budget("dividing_walls", 6u), 0.6);
    EXPECT_DOUBLE_EQ(budget("dividing_walls", 12u), 2.0);

    const auto setup = makeProblem(spec)->makeSetup();
    EXPECT_DOUBLE_EQ(setup->getSpaceInformation()->getStateValidityCheckingResolution(), 5e-6);
}

TEST(ProblemsGeometry, MakeProblemErrorsNameTheField)
{
    ProblemSpec unknown;
    unknown.name = "kitchen_sink";
    EXPECT_EQ(messageOf(unknown).rfind("unknown problem 'kitchen_sink'; expected one of dividing_walls", 0), 0u)
        << messageOf(unknown);

    ProblemSpec lowDimension;
    lowDimension.dimension = 1u;
    EXPECT_EQ(messageOf(lowDimension).rfind("dim:", 0), 0u) << messageOf(lowDimension);

    ProblemSpec noInstance;
    noInstance.name = "random_rectangles";
    noInstance.instance = 0u;
    EXPECT_EQ(messageOf(noInstance).rfind("instance:", 0), 0u) << messageOf(noInstance);

    for (double resolution : {0.0, -1e-3, 2.0, std::nan("")})
    {
        ProblemSpec badResolution;
        badResolution.resolution = resolution;
        EXPECT_EQ(messageOf(badResolution).rfind("resolution:", 0), 0u) << messageOf(badResolution);
    }
}
