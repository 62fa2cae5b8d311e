// The sparse-check schedule: bisection order, nesting across levels, the cap at full resolution, the checker's
// resumption and invalid-state handling, and the full-resolution sweep that continues a sparse prefix.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "gitstar/planner/informed/BisectionSchedule.h"
#include "gitstar/planner/informed/SparseCollisionChecker.h"

using gitstar::informed::BisectionSchedule;
using gitstar::informed::EdgeCheckResult;
using gitstar::informed::SparseCollisionChecker;

namespace
{
    std::vector<std::uint32_t> positions(std::uint32_t segments, std::uint32_t count)
    {
        BisectionSchedule schedule;
        schedule.reset(segments);
        std::vector<std::uint32_t> result;
        std::uint32_t position = 0u;
        while (result.size() < count && schedule.next(position))
        {
            result.push_back(position);
        }
        return result;
    }

    /** Counts checks and reports invalid states in x0 within [lo, hi]. */
    class StripChecker : public ompl::base::StateValidityChecker
    {
    public:
        StripChecker(const ompl::base::SpaceInformationPtr &si, double lo, double hi)
            : ompl::base::StateValidityChecker(si), lo_(lo), hi_(hi)
        {
        }
        bool isValid(const ompl::base::State *state) const override
        {
            ++calls;
            const double x = state->as<ompl::base::RealVectorStateSpace::StateType>()->values[0];
            checked.push_back(x);
            return x < lo_ || x > hi_;
        }
        mutable unsigned int calls{0u};
        mutable std::vector<double> checked;

    private:
        double lo_, hi_;
    };

    struct Line
    {
        ompl::base::SpaceInformationPtr si;
        std::shared_ptr<StripChecker> checker;
        ompl::base::State *a;
        ompl::base::State *b;

        Line(double lo, double hi)
        {
            auto space = std::make_shared<ompl::base::RealVectorStateSpace>(1u);
            space->setBounds(0.0, 1.0);
            si = std::make_shared<ompl::base::SpaceInformation>(space);
            checker = std::make_shared<StripChecker>(si, lo, hi);
            si->setStateValidityChecker(checker);
            si->setup();
            a = si->allocState();
            b = si->allocState();
            a->as<ompl::base::RealVectorStateSpace::StateType>()->values[0] = 0.0;
            b->as<ompl::base::RealVectorStateSpace::StateType>()->values[0] = 1.0;
        }
        ~Line()
        {
            si->freeState(a);
            si->freeState(b);
        }
    };
}  // namespace

TEST(EitstarBisectionSchedule, VisitsMidpointsBreadthFirst)
{
    EXPECT_EQ(positions(8u, 100u), (std::vector<std::uint32_t>{4, 2, 6, 1, 3, 5, 7}));
    EXPECT_EQ(positions(16u, 7u), (std::vector<std::uint32_t>{8, 4, 12, 2, 6, 10, 14}));
}

TEST(EitstarBisectionSchedule, CoversEveryInteriorPositionExactlyOnce)
{
    for (std::uint32_t segments : {1u, 2u, 3u, 7u, 10u, 99u, 1000u})
    {
        const auto all = positions(segments, 1u << 20);
        ASSERT_EQ(all.size(), segments - 1u) << segments;
        const std::set<std::uint32_t> unique(all.begin(), all.end());
        EXPECT_EQ(unique.size(), all.size());
        if (!all.empty())
        {
            EXPECT_EQ(*unique.begin(), 1u);
            EXPECT_EQ(*unique.rbegin(), segments - 1u);
        }
    }
}

TEST(EitstarBisectionSchedule, LevelsNestAsPrefixes)
{
    // Levels check 1, 3, 7, 15 positions; each level's set contains the previous one's.
    const auto all = positions(1000u, 1000u);
    std::set<std::uint32_t> previous;
    for (std::uint32_t level = 1u; level < 1000u; level = 2u * level + 1u)
    {
        const std::set<std::uint32_t> current(all.begin(), all.begin() + level);
        EXPECT_TRUE(std::includes(current.begin(), current.end(), previous.begin(), previous.end()));
        previous = current;
    }
    BisectionSchedule schedule;
    schedule.reset(1000u);
    schedule.skip(7u);
    std::uint32_t next = 0u;
    ASSERT_TRUE(schedule.next(next));
    EXPECT_EQ(next, all[7]);
}

TEST(EitstarBisectionSchedule, SkipResumesExactlyAnywhere)
{
    for (std::uint32_t segments : {2u, 5u, 64u, 100u, 1023u, 1025u})
    {
        const auto all = positions(segments, 1u << 20);
        for (std::uint32_t skipped = 0u; skipped <= all.size(); ++skipped)
        {
            BisectionSchedule schedule;
            schedule.reset(segments);
            schedule.skip(skipped);
            std::vector<std::uint32_t> rest;
            std::uint32_t position = 0u;
            while (schedule.next(position))
            {
                rest.push_back(position);
            }
            ASSERT_EQ(rest, std::vector<std::uint32_t>(all.begin() + skipped, all.end()))
                << segments << " skip " << skipped;
        }
    }
}

TEST(EitstarBisectionSchedule, HugeEdgesNeedNoMemoryOrTimeToResume)
{
    // Four billion segments: a FIFO of intervals would need gigabytes; skipping must not walk the prefix.
    BisectionSchedule schedule;
    schedule.reset(4000000000u);
    schedule.skip(3000000000u);
    std::uint32_t position = 0u;
    ASSERT_TRUE(schedule.next(position));
    EXPECT_GE(position, 1u);
    EXPECT_LT(position, 4000000000u);
}

TEST(EitstarSparseChecker, CapsChecksAtFullResolution)
{
    Line line(2.0, 3.0);  // never invalid
    SparseCollisionChecker checker(line.si);
    std::uint32_t done = 0u;
    // 10 segments: 9 interior states, whatever the level asks for.
    EXPECT_EQ(checker.check(line.a, line.b, 10u, done, 1000u, nullptr), EdgeCheckResult::Valid);
    EXPECT_EQ(done, 9u);
    EXPECT_EQ(line.checker->calls, 9u);
    for (double x : line.checker->checked)
    {
        EXPECT_GT(x, 0.0);
        EXPECT_LT(x, 1.0);
    }
}

TEST(EitstarSparseChecker, ResumesWithoutRecheckingAndNests)
{
    Line line(2.0, 3.0);
    SparseCollisionChecker checker(line.si);
    std::uint32_t done = 0u;
    EXPECT_EQ(checker.check(line.a, line.b, 64u, done, 1u, nullptr), EdgeCheckResult::Valid);
    EXPECT_EQ(done, 1u);
    EXPECT_DOUBLE_EQ(line.checker->checked.back(), 0.5);
    EXPECT_EQ(checker.check(line.a, line.b, 64u, done, 3u, nullptr), EdgeCheckResult::Valid);
    EXPECT_EQ(done, 3u);
    EXPECT_EQ(line.checker->calls, 3u);
    EXPECT_DOUBLE_EQ(line.checker->checked[1], 0.25);
    EXPECT_DOUBLE_EQ(line.checker->checked[2], 0.75);
    // Asking for a level already reached costs nothing.
    EXPECT_EQ(checker.check(line.a, line.b, 64u, done, 3u, nullptr), EdgeCheckResult::Valid);
    EXPECT_EQ(line.checker->calls, 3u);
    // The full check continues the same sequence: 63 interior states in total, none twice.
    EXPECT_EQ(checker.check(line.a, line.b, 64u, done, 1000000u, nullptr), EdgeCheckResult::Valid);
    EXPECT_EQ(done, 63u);
    const std::set<double> unique(line.checker->checked.begin(), line.checker->checked.end());
    EXPECT_EQ(unique.size(), 63u);
    EXPECT_EQ(line.checker->calls, 63u);
}

TEST(EitstarSparseChecker, SparseLevelsMissThinObstaclesThatTheFullCheckFinds)
{
    Line line(0.30, 0.31);  // a thin strip, not at a dyadic point of the first levels
    SparseCollisionChecker checker(line.si);
    std::uint32_t done = 0u;
    EXPECT_EQ(checker.check(line.a, line.b, 1000u, done, 7u, nullptr), EdgeCheckResult::Valid);
    EXPECT_EQ(done, 7u);
    EXPECT_EQ(checker.check(line.a, line.b, 1000u, done, 999u, nullptr), EdgeCheckResult::Invalid);
    EXPECT_LT(done, 999u);
}

TEST(EitstarSparseChecker, SparseLevelStopsWhenTerminationFiresAndKeepsItsPrefix)
{
    Line line(2.0, 3.0);
    SparseCollisionChecker checker(line.si);
    const ompl::base::PlannerTerminationCondition ptc = ompl::base::plannerAlwaysTerminatingCondition();
    std::uint32_t done = 0u;
    EXPECT_EQ(checker.check(line.a, line.b, 100000u, done, 50000u, &ptc), EdgeCheckResult::Interrupted);
    EXPECT_LT(done, 1000u);
    EXPECT_EQ(line.checker->calls, done);
}

TEST(EitstarSparseChecker, FullCheckStopsWhenTerminationFiresAndKeepsTheEarlierCount)
{
    Line line(2.0, 3.0);
    SparseCollisionChecker checker(line.si);
    std::uint32_t done = 0u;
    ASSERT_EQ(checker.check(line.a, line.b, 100000u, done, 7u, nullptr), EdgeCheckResult::Valid);
    const ompl::base::PlannerTerminationCondition ptc = ompl::base::plannerAlwaysTerminatingCondition();
    EXPECT_EQ(checker.check(line.a, line.b, 100000u, done, 100000u, &ptc), EdgeCheckResult::Interrupted);
    // The sweep's positions are not a schedule prefix, so the count stays at the sparse level.
    EXPECT_EQ(done, 7u);
    EXPECT_LT(line.checker->calls, 7u + 1000u);
}

TEST(EitstarSparseChecker, FullCheckVisitsEveryRemainingPositionOnceAfterAnyPrefix)
{
    for (std::uint32_t segments : {2u, 3u, 4u, 5u, 17u, 64u, 100u, 1025u})
    {
        for (std::uint32_t prefix : {0u, 1u, 2u, 3u, 7u, 15u})
        {
            Line line(2.0, 3.0);
            SparseCollisionChecker checker(line.si);
            std::uint32_t done = 0u;
            ASSERT_EQ(checker.check(line.a, line.b, segments, done, prefix, nullptr), EdgeCheckResult::Valid);
            ASSERT_EQ(checker.check(line.a, line.b, segments, done, segments, nullptr), EdgeCheckResult::Valid);
            EXPECT_EQ(done, segments - 1u);
            EXPECT_EQ(line.checker->calls, segments - 1u) << segments << " prefix " << prefix;
            std::set<long> grid;
            for (double x : line.checker->checked)
            {
                grid.insert(std::lround(x * segments));
            }
            EXPECT_EQ(grid.size(), segments - 1u);
            if (!grid.empty())
            {
                EXPECT_EQ(*grid.begin(), 1);
                EXPECT_EQ(*grid.rbegin(), static_cast<long>(segments) - 1);
            }
        }
    }
}

TEST(EitstarSparseChecker, FullCheckCoversTheEdgeCoarselyFirst)
{
    // The first states of a full check are spread over the whole edge, so an obstacle anywhere is met early.
    Line line(2.0, 3.0);
    SparseCollisionChecker checker(line.si);
    std::uint32_t done = 0u;
    ASSERT_EQ(checker.check(line.a, line.b, 1000u, done, 1000u, nullptr), EdgeCheckResult::Valid);
    std::vector<double> first(line.checker->checked.begin(), line.checker->checked.begin() + 15);
    std::sort(first.begin(), first.end());
    double widestGap = first.front();
    for (std::size_t i = 1u; i < first.size(); ++i)
    {
        widestGap = std::max(widestGap, first[i] - first[i - 1u]);
    }
    widestGap = std::max(widestGap, 1.0 - first.back());
    EXPECT_LT(widestGap, 0.14);
}

TEST(EitstarSparseChecker, FullCheckFindsAThinObstacleWithoutSparseLevels)
{
    Line line(0.30, 0.3001);
    SparseCollisionChecker checker(line.si);
    std::uint32_t done = 0u;
    EXPECT_EQ(checker.check(line.a, line.b, 100000u, done, 100000u, nullptr), EdgeCheckResult::Invalid);
}

TEST(EitstarSparseChecker, InterpolatesExactlyAsTheStateSpace)
{
    // The checker interpolates real vectors itself; the states must be the space's own, bit for bit.
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(3u);
    space->setBounds(-1.0, 1.0);
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    std::vector<std::vector<double>> checked;
    si->setStateValidityChecker(
        [&checked](const ompl::base::State *state)
        {
            const double *x = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            checked.push_back({x[0], x[1], x[2]});
            return true;
        });
    si->setup();
    ompl::base::State *a = si->allocState();
    ompl::base::State *b = si->allocState();
    ompl::base::State *expected = si->allocState();
    const double from[3] = {-0.731, 0.1234567, 0.9};
    const double to[3] = {0.377, -0.99, 0.3333333};
    for (unsigned int d = 0u; d < 3u; ++d)
    {
        a->as<ompl::base::RealVectorStateSpace::StateType>()->values[d] = from[d];
        b->as<ompl::base::RealVectorStateSpace::StateType>()->values[d] = to[d];
    }
    SparseCollisionChecker checker(si);
    std::uint32_t done = 0u;
    const std::uint32_t segments = 777u;
    ASSERT_EQ(checker.check(a, b, segments, done, 3u, nullptr), EdgeCheckResult::Valid);
    ASSERT_EQ(checker.check(a, b, segments, done, segments, nullptr), EdgeCheckResult::Valid);
    ASSERT_EQ(checked.size(), segments - 1u);
    std::set<std::uint32_t> matched;
    for (std::uint32_t position = 1u; position < segments; ++position)
    {
        space->interpolate(a, b, static_cast<double>(position) * (1.0 / segments), expected);
        const double *x = expected->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        for (std::size_t i = 0u; i < checked.size(); ++i)
        {
            if (checked[i][0] == x[0] && checked[i][1] == x[1] && checked[i][2] == x[2])
            {
                matched.insert(position);
                break;
            }
        }
    }
    EXPECT_EQ(matched.size(), segments - 1u);
    si->freeState(a);
    si->freeState(b);
    si->freeState(expected);
}
