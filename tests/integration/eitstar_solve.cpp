// EIT* end to end on small box worlds: solutions are valid at the checking resolution, improve monotonically,
// converge, survive resumption and reuse, work with several starts and goals, inside ompl::tools::Benchmark, and
// honour the termination condition promptly.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <thread>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "eitstar_fixtures.h"
#include "gitstar/planner/EITstar.h"

using namespace gitstar;
using eitstar_test::makeSetup;

namespace
{
    using StateVector = std::vector<double>;
    using Path = std::vector<StateVector>;

    /** Every intermediate solution the planner reports, copied out of the callback. */
    struct Recorder
    {
        std::vector<double> costs;
        std::vector<Path> paths;

        void attach(const ompl::base::ProblemDefinitionPtr &pdef, unsigned int dimension)
        {
            pdef->setIntermediateSolutionCallback(
                [this, dimension](const ompl::base::Planner *, const std::vector<const ompl::base::State *> &states,
                                  const ompl::base::Cost cost)
                {
                    costs.push_back(cost.value());
                    Path path;
                    for (const ompl::base::State *state : states)
                    {
                        const double *x = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                        path.emplace_back(x, x + dimension);
                    }
                    paths.push_back(path);
                });
        }
    };

    /** Checks a path: starts at a start, ends in the goal, every segment valid at the resolution; returns its
        length. */
    double checkPath(const ompl::geometric::SimpleSetup &setup, const Path &path)
    {
        const auto &si = setup.getSpaceInformation();
        const auto &pdef = setup.getProblemDefinition();
        EXPECT_GE(path.size(), 2u);
        ompl::base::ScopedState<> a(si), b(si);
        const auto assign = [](ompl::base::ScopedState<> &s, const StateVector &x)
        {
            for (std::size_t i = 0; i < x.size(); ++i)
            {
                s[i] = x[i];
            }
        };
        bool startsAtStart = false;
        assign(a, path.front());
        for (unsigned int i = 0; i < pdef->getStartStateCount(); ++i)
        {
            startsAtStart |= si->distance(a.get(), pdef->getStartState(i)) < 1e-12;
        }
        EXPECT_TRUE(startsAtStart);
        assign(b, path.back());
        EXPECT_TRUE(pdef->getGoal()->isSatisfied(b.get()));
        double length = 0.0;
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
        {
            assign(a, path[i]);
            assign(b, path[i + 1]);
            EXPECT_TRUE(si->isValid(a.get()));
            EXPECT_TRUE(si->checkMotion(a.get(), b.get())) << "segment " << i;
            length += si->distance(a.get(), b.get());
        }
        return length;
    }

    void solvesAndReportsValidImprovingPaths(unsigned int dimension, double seconds)
    {
        auto setup = makeSetup(eitstar_test::dividingWalls(dimension), 1e-4);
        auto planner = std::make_shared<EITstar>(setup->getSpaceInformation());
        setup->setPlanner(planner);
        setup->setup();
        Recorder recorder;
        recorder.attach(setup->getProblemDefinition(), dimension);
        EXPECT_EQ(setup->solve(ompl::base::timedPlannerTerminationCondition(seconds)),
                  ompl::base::PlannerStatus::EXACT_SOLUTION);
        ASSERT_FALSE(recorder.costs.empty());
        for (std::size_t i = 0; i < recorder.paths.size(); ++i)
        {
            EXPECT_NEAR(checkPath(*setup, recorder.paths[i]), recorder.costs[i], 1e-9);
            if (i > 0u)
            {
                EXPECT_LT(recorder.costs[i], recorder.costs[i - 1u]);
            }
        }
        EXPECT_DOUBLE_EQ(recorder.costs.back(), planner->bestCost().value());
        const auto &solution = setup->getProblemDefinition()->getSolutionPath();
        ASSERT_TRUE(solution);
        EXPECT_NEAR(solution->cost(setup->getProblemDefinition()->getOptimizationObjective()).value(),
                    recorder.costs.back(), 1e-9);
        EXPECT_EQ(setup->getProblemDefinition()->getSolutions().front().plannerName_, "EITstar");
    }
}  // namespace

TEST(EitstarSolve, DividingWallsR2)
{
    solvesAndReportsValidImprovingPaths(2u, 1.0);
}

TEST(EitstarSolve, DividingWallsR4)
{
    solvesAndReportsValidImprovingPaths(4u, 2.0);
}

TEST(EitstarSolve, DividingWallsR8)
{
    solvesAndReportsValidImprovingPaths(8u, 3.0);
}

TEST(EitstarSolve, NarrowGapR4)
{
    auto setup = makeSetup(eitstar_test::wallWithGap(4u, 0.02), 1e-4);
    setup->setPlanner(std::make_shared<EITstar>(setup->getSpaceInformation()));
    EXPECT_EQ(setup->solve(2.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    Path path;
    for (const auto *state : setup->getSolutionPath().getStates())
    {
        const double *x = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        path.emplace_back(x, x + 4);
    }
    checkPath(*setup, path);
}

namespace
{
    double threadCpuSeconds()
    {
        timespec now{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
        return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
    }
}  // namespace

TEST(EitstarSolve, ConvergesToTheStraightLineInAnEmptyCube)
{
    auto setup = makeSetup(eitstar_test::emptyCube(4u), 1e-3);
    auto planner = std::make_shared<EITstar>(setup->getSpaceInformation());
    setup->setPlanner(planner);
    setup->setup();
    // One second of this thread's CPU time: the budget means work, not wall time on a loaded machine.
    const double start = threadCpuSeconds();
    EXPECT_EQ(
        setup->solve(ompl::base::PlannerTerminationCondition([start] { return threadCpuSeconds() - start >= 1.0; })),
        ompl::base::PlannerStatus::EXACT_SOLUTION);
    const double straight = 0.8 * std::sqrt(4.0);
    EXPECT_LE(planner->bestCost().value(), 1.01 * straight);
    EXPECT_GE(planner->bestCost().value(), straight - 1e-9);
}

TEST(EitstarSolve, ImprovesInAnEmptyCubeWithoutTheDirectStartGoalEdge)
{
    auto setup = makeSetup(eitstar_test::emptyCube(4u), 1e-3);
    auto planner = std::make_shared<EITstar>(setup->getSpaceInformation());
    planner->setConnectStartsToGoals(false);
    setup->setPlanner(planner);
    setup->setup();
    Recorder recorder;
    recorder.attach(setup->getProblemDefinition(), 4u);
    const double start = threadCpuSeconds();
    EXPECT_EQ(
        setup->solve(ompl::base::PlannerTerminationCondition([start] { return threadCpuSeconds() - start >= 1.0; })),
        ompl::base::PlannerStatus::EXACT_SOLUTION);
    ASSERT_FALSE(recorder.costs.empty());
    for (std::size_t i = 1; i < recorder.costs.size(); ++i)
    {
        EXPECT_LT(recorder.costs[i], recorder.costs[i - 1]);
    }
    EXPECT_LE(recorder.costs.back(), 1.1 * 0.8 * std::sqrt(4.0));
}

TEST(EitstarSolve, ResumingKeepsImproving)
{
    auto setup = makeSetup(eitstar_test::dividingWalls(4u), 1e-4);
    auto planner = std::make_shared<EITstar>(setup->getSpaceInformation());
    setup->setPlanner(planner);
    ASSERT_EQ(setup->solve(0.5), ompl::base::PlannerStatus::EXACT_SOLUTION);
    const double first = planner->bestCost().value();
    const auto iterations = [&]
    { return std::stoull(planner->getPlannerProgressProperties().at("iterations INTEGER")()); };
    const auto firstIterations = iterations();
    setup->getProblemDefinition()->clearSolutionPaths();
    ASSERT_EQ(setup->solve(0.5), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_LE(planner->bestCost().value(), first);
    EXPECT_GT(iterations(), firstIterations);
    // The best solution is registered again although the user cleared the problem's solutions.
    EXPECT_TRUE(setup->getProblemDefinition()->hasExactSolution());
}

TEST(EitstarSolve, ClearThenNewProblemWorks)
{
    auto setup = makeSetup(eitstar_test::dividingWalls(2u), 1e-4);
    const auto &si = setup->getSpaceInformation();
    auto planner = std::make_shared<EITstar>(si);
    setup->setPlanner(planner);
    ASSERT_EQ(setup->solve(0.3), ompl::base::PlannerStatus::EXACT_SOLUTION);

    // Same space, new query, as the service does between requests.
    planner->clear();
    auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
    ompl::base::ScopedState<> start(si), goal(si);
    start[0] = 0.9;
    start[1] = 0.1;
    goal[0] = 0.1;
    goal[1] = 0.9;
    pdef->setStartAndGoalStates(start, goal);
    auto objective = std::make_shared<ompl::base::PathLengthOptimizationObjective>(si);
    objective->setCostThreshold(ompl::base::Cost(0.0));
    pdef->setOptimizationObjective(objective);
    planner->setProblemDefinition(pdef);
    EXPECT_TRUE(std::isinf(planner->bestCost().value()));
    ASSERT_EQ(planner->solve(ompl::base::timedPlannerTerminationCondition(0.5)),
              ompl::base::PlannerStatus::EXACT_SOLUTION);
    const auto path = std::static_pointer_cast<ompl::geometric::PathGeometric>(pdef->getSolutionPath());
    EXPECT_LT(si->distance(path->getState(0), start.get()), 1e-12);
    EXPECT_TRUE(pdef->getGoal()->isSatisfied(path->getStates().back()));
    EXPECT_TRUE(path->check());
}

TEST(EitstarSolve, SeveralStartsAndGoals)
{
    auto setup = makeSetup(eitstar_test::dividingWalls(2u), 1e-4);
    const auto &si = setup->getSpaceInformation();
    auto pdef = setup->getProblemDefinition();
    ompl::base::ScopedState<> extraStart(si);
    extraStart[0] = 0.05;
    extraStart[1] = 0.1;
    pdef->addStartState(extraStart);
    auto goals = std::make_shared<ompl::base::GoalStates>(si);
    ompl::base::ScopedState<> g1(si), g2(si);
    g1[0] = 0.95;
    g1[1] = 0.5;
    g2[0] = 0.95;
    g2[1] = 0.9;
    goals->addState(g1);
    goals->addState(g2);
    pdef->setGoal(goals);
    auto planner = std::make_shared<EITstar>(si);
    planner->setMaxNumberOfGoals(2u);
    EXPECT_TRUE(planner->params().setParam("set_max_num_goals", "2"));
    setup->setPlanner(planner);
    ASSERT_EQ(setup->solve(1.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    Path path;
    for (const auto *state : setup->getSolutionPath().getStates())
    {
        const double *x = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        path.emplace_back(x, x + 2);
    }
    checkPath(*setup, path);
}

TEST(EitstarSolve, DeclaresUpstreamParameters)
{
    auto setup = makeSetup(eitstar_test::emptyCube(2u));
    EITstar planner(setup->getSpaceInformation());
    const auto &params = planner.params();
    EXPECT_EQ(params.getParam("batch_size")->getValue(), "100");
    EXPECT_EQ(params.getParam("rewire_factor")->getValue(), "1.001");
    EXPECT_EQ(params.getParam("use_k_nearest")->getValue(), "1");
    EXPECT_EQ(params.getParam("use_graph_pruning")->getValue(), "1");
    EXPECT_EQ(params.getParam("find_approximate_solutions")->getValue(), "1");
    EXPECT_EQ(params.getParam("set_max_num_goals")->getValue(), "1");
    EXPECT_EQ(params.getParam("initial_num_sparse_collision_checks")->getValue(), "1");
    EXPECT_TRUE(planner.params().setParam("batch_size", "250"));
    EXPECT_EQ(planner.getBatchSize(), 250u);
    for (const char *name : {"iterations INTEGER", "best cost DOUBLE", "state collision checks INTEGER",
                             "edge collision checks INTEGER", "nearest neighbour calls INTEGER"})
    {
        EXPECT_EQ(planner.getPlannerProgressProperties().count(name), 1u) << name;
    }
}

TEST(EitstarSolve, RadiusNeighbourhoodsAlsoSolve)
{
    auto setup = makeSetup(eitstar_test::dividingWalls(4u), 1e-4);
    auto planner = std::make_shared<EITstar>(setup->getSpaceInformation());
    planner->setUseKNearest(false);
    setup->setPlanner(planner);
    EXPECT_EQ(setup->solve(2.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(setup->getSolutionPath().check());
}

TEST(EitstarSolve, ApproximateSolutionWhenNoExactOneExists)
{
    eitstar_test::World world = eitstar_test::emptyCube(2u);
    // A closed box around the goal.
    world.obstacles.push_back(eitstar_test::boxAround({0.9, 0.9}, {0.1, 0.1}));
    world.goal = {0.9, 0.9};
    world.obstacles.clear();
    world.obstacles.push_back(eitstar_test::boxAround({0.5, 0.5}, {2.0, 0.1}));  // a wall without a gap
    auto setup = makeSetup(world, 1e-3);
    setup->setPlanner(std::make_shared<EITstar>(setup->getSpaceInformation()));
    EXPECT_EQ(setup->solve(0.3), ompl::base::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_TRUE(setup->getProblemDefinition()->hasApproximateSolution());
}

TEST(EitstarSolve, WorksInsideOmplBenchmark)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto setup = makeSetup(eitstar_test::dividingWalls(2u), 1e-4);
    ompl::tools::Benchmark benchmark(*setup, "eitstar");
    benchmark.addPlanner(std::make_shared<EITstar>(setup->getSpaceInformation()));
    ompl::tools::Benchmark::Request request(0.3, 1024.0, 2u, 0.02, false, false, false);
    benchmark.benchmark(request);
    const auto &experiment = benchmark.getRecordedExperimentData();
    ASSERT_EQ(experiment.planners.size(), 1u);
    const auto &planner = experiment.planners.front();
    EXPECT_EQ(planner.runs.size(), 2u);
    const auto &names = planner.progressPropertyNames;
    EXPECT_NE(std::find(names.begin(), names.end(), "best cost DOUBLE"), names.end());
    EXPECT_NE(std::find(names.begin(), names.end(), "iterations INTEGER"), names.end());
    ASSERT_EQ(planner.runsProgressData.size(), 2u);
    EXPECT_FALSE(planner.runsProgressData.front().empty());
    bool sawFiniteCost = false;
    for (const auto &sample : planner.runsProgressData.front())
    {
        const auto it = sample.find("best cost DOUBLE");
        ASSERT_NE(it, sample.end());
        sawFiniteCost |= std::isfinite(std::stod(it->second));
    }
    EXPECT_TRUE(sawFiniteCost);
    for (const auto &run : planner.runs)
    {
        EXPECT_EQ(run.at("solved BOOLEAN"), "1");
    }
}

namespace
{
    /** Solves with a termination condition that fires `after` seconds in and returns how long solve took to
        return after it fired. */
    double returnDelayAfterTermination(const ompl::geometric::SimpleSetupPtr &setup,
                                       const ompl::base::PlannerPtr &planner, double after)
    {
        setup->setPlanner(planner);
        setup->setup();
        const auto start = std::chrono::steady_clock::now();
        const auto fire = start + std::chrono::duration<double>(after);
        planner->solve(
            ompl::base::PlannerTerminationCondition([fire] { return std::chrono::steady_clock::now() >= fire; }));
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - fire).count();
    }

    /** A box world whose validity check is artificially slow, so that one batch takes long. */
    class SlowChecker : public ompl::base::StateValidityChecker
    {
    public:
        explicit SlowChecker(const ompl::base::SpaceInformationPtr &si) : ompl::base::StateValidityChecker(si) {}
        bool isValid(const ompl::base::State *) const override
        {
            const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(20);
            while (std::chrono::steady_clock::now() < until)
            {
            }
            return true;
        }
    };
}  // namespace

TEST(EitstarSolve, TerminationDuringSamplingReturnsQuickly)
{
    auto setup = makeSetup(eitstar_test::emptyCube(4u), 1e-3);
    setup->setStateValidityChecker(std::make_shared<SlowChecker>(setup->getSpaceInformation()));
    auto planner = std::make_shared<EITstar>(setup->getSpaceInformation());
    planner->setBatchSize(10000u);  // one batch takes at least 0.2 s
    EXPECT_LT(returnDelayAfterTermination(setup, planner, 0.05), 0.1);
    EXPECT_EQ(planner->engine().statistics().batches.get(), 0u);
}

TEST(EitstarSolve, TerminationDuringALongEdgeCheckReturnsQuickly)
{
    // At this resolution one edge across the cube needs tens of millions of checks.
    auto setup = makeSetup(eitstar_test::wallWithGap(4u, 0.05), 1e-8);
    auto planner = std::make_shared<EITstar>(setup->getSpaceInformation());
    EXPECT_LT(returnDelayAfterTermination(setup, planner, 0.2), 0.1);
    EXPECT_GT(planner->engine().statistics().edgeStateChecks.get(), 0u);
}
