// GIT* end to end: with the paper's heuristic and with EIT*'s own heuristic it solves the benchmark problems with
// valid, strictly improving paths; with heuristic `eit` and every feature off it is exactly EIT*.
#include <cmath>
#include <ctime>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "gitstar/planner/EITstar.h"
#include "gitstar/planner/GITstar.h"
#include "gitstar/planner/bench/PlannerFactory.h"
#include "gitstar/planner/problems/Problem.h"

namespace ob = ompl::base;

namespace
{
    using Path = std::vector<std::vector<double>>;

    struct Solution
    {
        double cost;
        Path path;
    };

    /** Copies every intermediate solution out of the callback. */
    std::vector<Solution> *record(const ompl::geometric::SimpleSetup &setup, std::vector<Solution> &out)
    {
        const unsigned int dimension = setup.getSpaceInformation()->getStateDimension();
        setup.getProblemDefinition()->setIntermediateSolutionCallback(
            [&out, dimension](const ob::Planner *, const std::vector<const ob::State *> &states, const ob::Cost cost)
            {
                Solution solution{cost.value(), {}};
                for (const ob::State *state : states)
                {
                    const double *x = state->as<ob::RealVectorStateSpace::StateType>()->values;
                    solution.path.emplace_back(x, x + dimension);
                }
                out.push_back(std::move(solution));
            });
        return &out;
    }

    /** Asserts the path connects the start to the goal through valid motions and returns its length. */
    double checkPath(const ompl::geometric::SimpleSetup &setup, const Path &path)
    {
        const auto &si = setup.getSpaceInformation();
        const auto &pdef = setup.getProblemDefinition();
        EXPECT_GE(path.size(), 2u);
        ob::ScopedState<> a(si), b(si);
        const auto assign = [](ob::ScopedState<> &s, const std::vector<double> &x)
        {
            for (std::size_t i = 0u; i < x.size(); ++i)
            {
                s[i] = x[i];
            }
        };
        assign(a, path.front());
        EXPECT_LT(si->distance(a.get(), pdef->getStartState(0u)), 1e-12) << "the path must start at the start";
        assign(b, path.back());
        EXPECT_TRUE(pdef->getGoal()->isSatisfied(b.get())) << "the path must end in the goal";
        double length = 0.0;
        for (std::size_t i = 0u; i + 1u < path.size(); ++i)
        {
            assign(a, path[i]);
            assign(b, path[i + 1u]);
            EXPECT_TRUE(si->checkMotion(a.get(), b.get())) << "segment " << i << " is in collision";
            length += si->distance(a.get(), b.get());
        }
        return length;
    }

    /** A budget of this thread's CPU time: it means work, not wall time on a loaded test machine. */
    ob::PlannerTerminationCondition cpuSeconds(double seconds)
    {
        const auto now = []
        {
            timespec time{};
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &time);
            return static_cast<double>(time.tv_sec) + 1e-9 * static_cast<double>(time.tv_nsec);
        };
        const double start = now();
        return ob::PlannerTerminationCondition([now, start, seconds] { return now() - start >= seconds; });
    }

    gitstar::problems::ProblemPtr problem(const std::string &name, unsigned int dimension)
    {
        gitstar::problems::ProblemSpec spec;
        spec.name = name;
        spec.dimension = dimension;
        spec.resolution = 1e-4;
        return gitstar::problems::makeProblem(spec);
    }

    class GitstarSolves : public ::testing::TestWithParam<std::tuple<std::string, std::string, unsigned int>>
    {
    };
}  // namespace

TEST_P(GitstarSolves, WithValidStrictlyImprovingPaths)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto &[heuristic, problemName, dimension] = GetParam();
    auto setup = problem(problemName, dimension)->makeSetup();
    auto planner = gitstar::PlannerFactory::create("gitstar:" + heuristic, setup->getSpaceInformation());
    setup->setPlanner(planner);
    std::vector<Solution> solutions;
    record(*setup, solutions);
    // Generous budgets: the test is about correctness; speed is measured by gitstar-bench.
    const double budget = dimension >= 8u ? 5.0 : 0.5;
    EXPECT_EQ(setup->solve(cpuSeconds(budget)), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_FALSE(solutions.empty());
    for (std::size_t i = 0u; i < solutions.size(); ++i)
    {
        EXPECT_NEAR(checkPath(*setup, solutions[i].path), solutions[i].cost, 1e-9);
        if (i > 0u)
        {
            EXPECT_LT(solutions[i].cost, solutions[i - 1u].cost) << "costs must strictly decrease";
        }
    }
    EXPECT_DOUBLE_EQ(setup->getProblemDefinition()->getSolutionPath()->length(), solutions.back().cost);
}

INSTANTIATE_TEST_SUITE_P(Benchmarks, GitstarSolves,
                         ::testing::Combine(::testing::Values("paper", "eit"),
                                            ::testing::Values("dividing_walls", "random_rectangles", "goal_enclosure"),
                                            ::testing::Values(2u, 4u, 8u)),
                         [](const auto &info) {
                             return std::get<0>(info.param) + "_" + std::get<1>(info.param) + "_R" +
                                    std::to_string(std::get<2>(info.param));
                         });

namespace
{
    /** The solution costs a planner reports in its first `iterations` iterations, from a fixed seed. */
    std::vector<double> costSequence(const ob::PlannerPtr &planner, const ompl::geometric::SimpleSetupPtr &setup,
                                     std::uint64_t iterations)
    {
        setup->setPlanner(planner);
        std::vector<Solution> solutions;
        record(*setup, solutions);
        const auto *informed = planner->as<gitstar::informed::InformedTreePlanner>();
        const ob::PlannerTerminationCondition afterIterations(
            [informed, iterations] { return informed->engine().statistics().iterations.get() >= iterations; });
        setup->solve(afterIterations);
        std::vector<double> costs;
        for (const auto &solution : solutions)
        {
            costs.push_back(solution.cost);
        }
        return costs;
    }
}  // namespace

namespace
{
    constexpr std::uint64_t kComparedIterations = 20000u;
    constexpr std::uint32_t kComparedSeed = 7u;

    /** The cost sequence of a planner on DW-R4 from the compared seed, with the given parameters switched off. */
    template <typename PlannerT>
    std::vector<double> dividingWallsCosts(const std::string &heuristic = "",
                                           const std::vector<std::string> &switchedOff = {})
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        ompl::RNG::setSeed(kComparedSeed);
        auto setup = problem("dividing_walls", 4u)->makeSetup();
        std::shared_ptr<PlannerT> planner;
        if constexpr (std::is_same_v<PlannerT, gitstar::GITstar>)
        {
            planner = std::make_shared<PlannerT>(setup->getSpaceInformation(), heuristic);
        }
        else
        {
            planner = std::make_shared<PlannerT>(setup->getSpaceInformation());
        }
        for (const std::string &parameter : switchedOff)
        {
            EXPECT_TRUE(planner->params().setParam(parameter, "0")) << parameter;
        }
        return costSequence(planner, setup, kComparedIterations);
    }
}  // namespace

TEST(GitstarIsEitstar, WithTheEitHeuristicAndEveryFeatureOff)
{
    const std::vector<double> eit = dividingWallsCosts<gitstar::EITstar>();
    const std::vector<double> git = dividingWallsCosts<gitstar::GITstar>(
        "eit", {"use_potential_field", "use_dynamic_importance", "use_adaptive_inflation", "use_adaptive_truncation"});
    ASSERT_GE(eit.size(), 2u) << "the comparison needs a few improvements to mean anything";
    EXPECT_EQ(git, eit);
}

TEST(GitstarIsEitstar, TheAdaptiveFactorsChangeTheSearch)
{
    // The counterpart of the test above: if switching the factors on changed nothing, the equality would prove
    // nothing about the switches.
    EXPECT_NE(dividingWallsCosts<gitstar::GITstar>("eit"), dividingWallsCosts<gitstar::EITstar>());
}

TEST(GitstarParameters, AreDeclaredAndValidated)
{
    auto setup = problem("dividing_walls", 2u)->makeSetup();
    gitstar::GITstar planner(setup->getSpaceInformation());
    for (const char *name : {"heuristic", "use_potential_field", "use_dynamic_importance", "use_adaptive_inflation",
                             "use_adaptive_truncation", "potential_radius", "batch_size", "rewire_factor"})
    {
        EXPECT_TRUE(planner.params().hasParam(name)) << name;
    }
    EXPECT_EQ(planner.getHeuristic(), "paper");
    EXPECT_TRUE(planner.params().setParam("heuristic", "eit"));
    EXPECT_EQ(planner.heuristic().toString(), gitstar::GITstar::resolveHeuristic("eit").toString());
    EXPECT_THROW(planner.setHeuristic("no_such_heuristic"), std::invalid_argument);
    EXPECT_THROW(planner.setHeuristic("(g_t +"), std::invalid_argument);
    EXPECT_EQ(planner.getHeuristic(), "eit") << "a bad heuristic keeps the previous one";
    planner.setHeuristic("(g_t + h_s, e_s)");
    EXPECT_EQ(planner.heuristic().componentCount(), 2u);
}

TEST(GitstarConverges, ToTheStraightLineInAnEmptyCube)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    for (const std::string heuristic : {"paper", "eit"})
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(4u);
        space->setBounds(0.0, 1.0);
        ompl::geometric::SimpleSetup setup(space);
        setup.setStateValidityChecker([](const ob::State *) { return true; });
        ob::ScopedState<> start(space), goal(space);
        for (unsigned int i = 0u; i < 4u; ++i)
        {
            start[i] = 0.1;
            goal[i] = 0.9;
        }
        setup.setStartAndGoalStates(start, goal);
        auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(setup.getSpaceInformation());
        objective->setCostThreshold(ob::Cost(0.0));
        setup.setOptimizationObjective(objective);
        setup.setPlanner(gitstar::PlannerFactory::create("gitstar:" + heuristic, setup.getSpaceInformation()));
        setup.getSpaceInformation()->setStateValidityCheckingResolution(1e-3);
        ASSERT_EQ(setup.solve(cpuSeconds(1.0)), ob::PlannerStatus::EXACT_SOLUTION) << heuristic;
        const double straightLine = 0.8 * 2.0;  // |(0.8, 0.8, 0.8, 0.8)|
        EXPECT_LE(setup.getProblemDefinition()->getSolutionPath()->length(), 1.01 * straightLine) << heuristic;
    }
}
