// GIT*'s additions to the EIT* engine: the potential field, dynamic importance, the adaptive factors and the
// G-heuristic key, each against hand-computed values.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "gitstar/planner/features/DynamicImportance.h"
#include "gitstar/planner/features/GitSearchFeatures.h"
#include "gitstar/planner/features/PotentialField.h"
#include "gitstar/planner/genetic/AdaptiveForwardPolicy.h"
#include "gitstar/planner/genetic/GHeuristicKey.h"
#include "gitstar/planner/heuristic/Builtins.h"
#include "gitstar/planner/informed/EitForwardPolicy.h"
#include "gitstar/planner/informed/EitReverseKey.h"

namespace ob = ompl::base;
using gitstar::features::DynamicImportance;
using gitstar::features::PotentialField;
using gitstar::features::PotentialFieldParameters;

namespace
{
    ob::SpaceInformationPtr unitSquare()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2u);
        space->setBounds(0.0, 1.0);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        return si;
    }

    /** An owned 2-D state. */
    struct Point
    {
        Point(const ob::SpaceInformationPtr &si, double x, double y) : si_(si), state(si->allocState())
        {
            auto *values = state->as<ob::RealVectorStateSpace::StateType>()->values;
            values[0] = x;
            values[1] = y;
        }
        ~Point() { si_->freeState(state); }
        ob::SpaceInformationPtr si_;
        ob::State *state;
    };

    PotentialFieldParameters fixedRadius(double radius)
    {
        PotentialFieldParameters parameters;
        parameters.influenceRadius = radius;
        return parameters;
    }
}  // namespace

TEST(PotentialField, SumsAttractionAndRepulsionWithinTheRadius)
{
    auto si = unitSquare();
    PotentialField field(si, fixedRadius(0.25));
    Point anchor(si, 0.0, 0.0), a(si, 0.5, 0.5), b(si, 0.6, 0.5), far(si, 0.9, 0.9), x(si, 0.5, 0.6);
    field.setAnchor(anchor.state);
    field.addInvalidSample(a.state);
    field.addInvalidSample(b.state);
    field.addInvalidSample(far.state);
    // 1/|x - anchor| - 1/|x - a| - 1/|x - b|; the sample at (0.9, 0.9) is 0.5 away, outside ρ0 = 0.25.
    EXPECT_NEAR(field.potentialAt(x.state), -15.790699012536516, 1e-9);
}

TEST(PotentialField, ClampsDistancesBelowTheMinimum)
{
    auto si = unitSquare();
    PotentialField field(si, fixedRadius(0.1));
    Point sample(si, 0.3, 0.3);
    field.addInvalidSample(sample.state);
    // No anchor: only the repulsion of a sample at distance 0, clamped to r_min = 1e-6.
    EXPECT_DOUBLE_EQ(field.potentialAt(sample.state), -1e6);
}

TEST(PotentialField, CachesPerStateAndRefreshesWhenSamplesArrive)
{
    auto si = unitSquare();
    PotentialField field(si, fixedRadius(0.2));
    Point anchor(si, 0.0, 0.0), x(si, 0.5, 0.5), near(si, 0.6, 0.5);
    field.setAnchor(anchor.state);
    field.addState(7u, x.state);
    const double before = field.potential(7u);
    EXPECT_NEAR(before, 1.0 / std::sqrt(0.5), 1e-12);
    EXPECT_DOUBLE_EQ(field.potential(7u), before);
    EXPECT_EQ(field.numEvaluations(), 1u) << "the second read must come from the cache";

    field.addInvalidSample(near.state);
    EXPECT_NEAR(field.potential(7u), before - 10.0, 1e-9);
    EXPECT_EQ(field.numEvaluations(), 2u);

    field.removeState(7u);
    EXPECT_DOUBLE_EQ(field.potential(7u), 0.0);
}

TEST(PotentialField, AutomaticRadiusIsTheRdiscRadiusOfTheGraph)
{
    auto si = unitSquare();
    PotentialField field(si, PotentialFieldParameters{});
    std::vector<std::unique_ptr<Point>> points;
    for (unsigned int i = 0u; i < 100u; ++i)
    {
        points.push_back(std::make_unique<Point>(si, 0.01 * i, 0.5));
        field.addState(i, points.back()->state);
    }
    // 2 [(1 + 1/2) (1 / π) (ln 100 / 100)]^(1/2) for the unit square.
    const double expected = 2.0 * std::sqrt(1.5 / M_PI * std::log(100.0) / 100.0);
    EXPECT_NEAR(field.influenceRadius(), expected, 1e-12);
}

TEST(DynamicImportance, CountsAppearancesInReverseExpansions)
{
    // Reverse expansions of a small graph: 0 -> {1, 2, 3}, then 1 -> {0, 2}, then 2 -> {1, 3}.
    DynamicImportance importance;
    const gitstar::informed::StateId first[] = {1u, 2u, 3u}, second[] = {0u, 2u}, third[] = {1u, 3u};
    importance.countExpansion(first, 3u);
    importance.countExpansion(second, 2u);
    importance.countExpansion(third, 2u);
    EXPECT_EQ(importance.importance(0u), 1.0);
    EXPECT_EQ(importance.importance(1u), 2.0);
    EXPECT_EQ(importance.importance(2u), 2.0);
    EXPECT_EQ(importance.importance(3u), 2.0);
    EXPECT_EQ(importance.importance(99u), 0.0);
    importance.forget(2u);
    EXPECT_EQ(importance.importance(2u), 0.0);
}

TEST(GitSearchFeatures, FeaturesThatAreOffReadZero)
{
    auto si = unitSquare();
    gitstar::features::GitSearchFeatures features(si, std::nullopt, false);
    Point x(si, 0.5, 0.5);
    features.onInvalidSample(x.state);
    features.onStateAdded(0u, x.state);
    const gitstar::informed::StateId neighbours[] = {0u};
    features.onReverseExpansion(1u, neighbours, 1u);
    EXPECT_EQ(features.potential(0u), 0.0);
    EXPECT_EQ(features.importance(0u), 0.0);
    EXPECT_EQ(features.potentialField(), nullptr);
}

TEST(AdaptiveFactors, MatchThePaperFormulas)
{
    using gitstar::genetic::adaptiveInflationFactor;
    using gitstar::genetic::adaptiveTruncationFactor;
    EXPECT_NEAR(adaptiveInflationFactor(4u, 100u), 1.2169982333265708, 1e-12);
    EXPECT_NEAR(adaptiveInflationFactor(16u, 1000u), 1.1713255147359198, 1e-12);
    EXPECT_NEAR(adaptiveTruncationFactor(100u), 1.0942477796076937, 1e-12);
    // Both fall towards 1 as samples accumulate.
    EXPECT_LT(adaptiveInflationFactor(8u, 100000u), adaptiveInflationFactor(8u, 1000u));
    EXPECT_LT(adaptiveTruncationFactor(100000u), adaptiveTruncationFactor(1000u));
}

TEST(AdaptiveForwardPolicy, IsEffortGreedyBeforeTheFirstSolutionAndEitStarWhenSwitchedOff)
{
    gitstar::genetic::AdaptiveForwardPolicy adaptive(true, true), off(false, false);
    gitstar::informed::EitForwardPolicy eit;
    gitstar::informed::ForwardPolicyInputs before{8u, 500u, false}, after{8u, 500u, true};
    EXPECT_TRUE(std::isinf(adaptive.inflationFactor(before)));
    EXPECT_NEAR(adaptive.inflationFactor(after), gitstar::genetic::adaptiveInflationFactor(8u, 500u), 1e-15);
    EXPECT_NEAR(adaptive.truncationFactor(after), gitstar::genetic::adaptiveTruncationFactor(500u), 1e-15);
    for (const auto &inputs : {before, after})
    {
        EXPECT_EQ(off.inflationFactor(inputs), eit.inflationFactor(inputs));
        EXPECT_EQ(off.truncationFactor(inputs), eit.truncationFactor(inputs));
    }
}

TEST(GHeuristicKey, TheEitHeuristicReproducesEitStarsKeyExactly)
{
    gitstar::genetic::GHeuristicKey key(gitstar::heuristic::builtinHeuristic("eit"));
    gitstar::informed::EitReverseKey reference;
    EXPECT_FALSE(key.readsPotential());
    EXPECT_FALSE(key.readsImportance());
    EXPECT_EQ(key.numComponents(), 3u);
    std::mt19937_64 random(42u);
    std::uniform_real_distribution<double> cost(0.0, 3.0), effort(0.0, 1e5);
    for (int i = 0; i < 10000; ++i)
    {
        gitstar::informed::ReverseEdgeTerms terms;
        terms.sourceCostToCome = cost(random);
        terms.targetCostToCome = cost(random);
        terms.sourceCostToGo = cost(random);
        terms.targetCostToGo = cost(random);
        terms.edgeCost = cost(random);
        terms.sourceEffortToGo = std::floor(effort(random));
        terms.edgeEffort = std::floor(effort(random));
        terms.targetEffortToCome = std::floor(effort(random));
        gitstar::informed::ReverseKeyValue expected{}, actual{};
        reference.compute(terms, expected);
        key.compute(terms, actual);
        ASSERT_EQ(actual, expected) << "at sample " << i;
    }
}

TEST(GHeuristicKey, ThePaperHeuristicReadsBothFeatures)
{
    gitstar::genetic::GHeuristicKey key(gitstar::heuristic::builtinHeuristic("paper"));
    EXPECT_TRUE(key.readsPotential());
    EXPECT_TRUE(key.readsImportance());
    EXPECT_EQ(key.numComponents(), 2u);
    gitstar::informed::ReverseEdgeTerms terms;
    terms.targetCostToCome = 4.0;
    terms.sourcePotential = 1.0;
    terms.targetPotential = 3.0;
    terms.targetImportance = 1.0;
    terms.sourceEffortToGo = 5.0;
    terms.edgeEffort = 4.0;
    terms.targetEffortToCome = 100.0;
    gitstar::informed::ReverseKeyValue value{};
    key.compute(terms, value);
    EXPECT_NEAR(value[0], (4.0 - M_PI) * std::log(3.0) / 2.0, 1e-12);
    EXPECT_NEAR(value[1], 3.0 * std::log(100.0), 1e-12);
}
