// GP machinery: portable randomness, ramped half-and-half, tournament selection, subtree crossover and point
// mutation keep trees valid and within the depth limit, and are deterministic under a seed.

#include <gtest/gtest.h>

#include <set>

#include "gitstar/planner/heuristic/Builtins.h"
#include "gitstar/planner/rgp/Initialisation.h"
#include "gitstar/planner/rgp/Random.h"
#include "gitstar/planner/rgp/Selection.h"
#include "gitstar/planner/rgp/Variation.h"

namespace
{
    using namespace gitstar::rgp;
    namespace h = gitstar::heuristic;

    /** A tree is valid if it prints and parses back to itself. */
    void expectValid(const h::Heuristic &heuristic)
    {
        EXPECT_EQ(h::Heuristic::parse(heuristic.toString()), heuristic) << heuristic.toString();
        EXPECT_GE(heuristic.componentCount(), 1u);
        EXPECT_LE(heuristic.componentCount(), 3u);
    }

    std::vector<h::Heuristic> population(std::uint64_t seed, std::size_t size = 60u)
    {
        Random random(seed);
        return rampedHalfAndHalf(size, PrimitiveSet(), InitialisationOptions(), {}, random);
    }

    TEST(RgpRandom, StateRoundTripAndPortableMappings)
    {
        Random a(42u);
        for (int i = 0; i < 10; ++i)
        {
            a.next();
        }
        Random b(7u);
        b.setState(a.state());
        EXPECT_EQ(a, b);
        for (int i = 0; i < 100; ++i)
        {
            EXPECT_EQ(a.below(13u), b.below(13u));
            const double u = a.uniform01();
            EXPECT_EQ(u, b.uniform01());
            EXPECT_GE(u, 0.0);
            EXPECT_LT(u, 1.0);
        }
        EXPECT_THROW(b.setState("not a state"), std::invalid_argument);
        EXPECT_THROW(a.below(0u), std::invalid_argument);
        // The first draws of std::mt19937_64 seeded with 5489 are fixed by the standard (its 10000th output is
        // 9981545732273789042), so every value derived from it by our own mappings is too.
        Random standard(5489u);
        std::uint64_t last = 0u;
        for (int i = 0; i < 10000; ++i)
        {
            last = standard.next();
        }
        EXPECT_EQ(last, 9981545732273789042ull);
    }

    TEST(RgpRandom, BelowCoversItsRange)
    {
        Random random(3u);
        std::set<std::uint64_t> seen;
        for (int i = 0; i < 2000; ++i)
        {
            const std::uint64_t value = random.below(7u);
            ASSERT_LT(value, 7u);
            seen.insert(value);
        }
        EXPECT_EQ(seen.size(), 7u);
        EXPECT_EQ(random.between(5u, 5u), 5u);
    }

    TEST(RgpInitialisation, RampedHalfAndHalfRespectsDepthAndKeepsSeedsFirst)
    {
        Random random(11u);
        const std::vector<h::Heuristic> seeds{h::builtinHeuristic("eit"), h::builtinHeuristic("paper")};
        const std::vector<h::Heuristic> result =
            rampedHalfAndHalf(40u, PrimitiveSet(), InitialisationOptions(), seeds, random);
        ASSERT_EQ(result.size(), 40u);
        EXPECT_EQ(result[0], seeds[0]);
        EXPECT_EQ(result[1], seeds[1]);
        std::set<std::size_t> depths;
        std::set<std::string> texts;
        for (std::size_t i = 2u; i < result.size(); ++i)
        {
            expectValid(result[i]);
            EXPECT_LE(result[i].depth(), 4u);
            EXPECT_LE(result[i].componentCount(), 2u);
            depths.insert(result[i].depth());
            texts.insert(result[i].toString());
        }
        // The ramp reaches the full depth (full trees of depth 4 exist).
        EXPECT_EQ(*depths.rbegin(), 4u);
        EXPECT_GE(depths.size(), 3u);
        // Duplicates are avoided.
        EXPECT_EQ(texts.size(), 38u);
    }

    TEST(RgpInitialisation, FullTreesHaveExactDepth)
    {
        Random random(5u);
        for (std::size_t depth = 0u; depth <= 4u; ++depth)
        {
            for (int i = 0; i < 20; ++i)
            {
                EXPECT_EQ(randomExpression(PrimitiveSet(), TreeMethod::Full, depth, random).depth(), depth);
                EXPECT_LE(randomExpression(PrimitiveSet(), TreeMethod::Grow, depth, random).depth(), depth);
            }
        }
    }

    TEST(RgpInitialisation, DeterministicUnderASeed)
    {
        EXPECT_EQ(population(99u), population(99u));
        EXPECT_NE(population(99u), population(100u));
    }

    TEST(RgpVariation, CrossoverKeepsTheDepthLimitAndValidity)
    {
        const std::vector<h::Heuristic> parents = population(21u);
        Random random(8u);
        const VariationOptions options;
        std::size_t changed = 0u;
        for (int i = 0; i < 2000; ++i)
        {
            const h::Heuristic &a = parents[random.below(parents.size())];
            const h::Heuristic &b = parents[random.below(parents.size())];
            const h::Heuristic child = subtreeCrossover(a, b, options, random);
            expectValid(child);
            ASSERT_LE(child.depth(), 4u) << a.toString() << " x " << b.toString() << " -> " << child.toString();
            EXPECT_EQ(child.componentCount(), a.componentCount());
            changed += child != a ? 1u : 0u;
        }
        // Crossover does something most of the time.
        EXPECT_GT(changed, 1000u);
    }

    TEST(RgpVariation, SeedsDeeperThanTheLimitNeverGetDeeper)
    {
        const h::Heuristic paper = h::builtinHeuristic("paper");
        ASSERT_GT(paper.depth(), 4u);
        const std::vector<h::Heuristic> others = population(4u);
        Random random(2u);
        for (int i = 0; i < 500; ++i)
        {
            const h::Heuristic child = subtreeCrossover(paper, others[random.below(others.size())], {}, random);
            EXPECT_LE(child.depth(), paper.depth());
            // A normal receiver stays within 4 even with the deep donor.
            EXPECT_LE(subtreeCrossover(others[random.below(others.size())], paper, {}, random).depth(), 4u);
        }
    }

    TEST(RgpVariation, PointMutationKeepsShapeAndChangesOneNode)
    {
        const std::vector<h::Heuristic> parents = population(31u);
        Random random(9u);
        std::size_t changed = 0u;
        for (int i = 0; i < 1000; ++i)
        {
            const h::Heuristic &parent = parents[random.below(parents.size())];
            const h::Heuristic child = pointMutation(parent, PrimitiveSet(), {}, random);
            expectValid(child);
            ASSERT_EQ(child.componentCount(), parent.componentCount());
            std::size_t differences = 0u;
            for (std::size_t c = 0u; c < parent.componentCount(); ++c)
            {
                const h::Expression &before = parent.component(c);
                const h::Expression &after = child.component(c);
                ASSERT_EQ(before.size(), after.size());
                for (std::size_t n = 0u; n < before.size(); ++n)
                {
                    EXPECT_EQ(before.node(n).arity(), after.node(n).arity());
                    differences += before.node(n) != after.node(n) ? 1u : 0u;
                }
            }
            EXPECT_LE(differences, 1u);
            EXPECT_EQ(child.depth(), parent.depth());
            changed += differences;
        }
        EXPECT_GT(changed, 950u);
    }

    TEST(RgpVariation, DeterministicUnderASeed)
    {
        const std::vector<h::Heuristic> parents = population(41u);
        auto offspring = [&parents](std::uint64_t seed)
        {
            Random random(seed);
            std::vector<h::Heuristic> children;
            for (int i = 0; i < 200; ++i)
            {
                const h::Heuristic &a = parents[random.below(parents.size())];
                const h::Heuristic &b = parents[random.below(parents.size())];
                children.push_back(pointMutation(subtreeCrossover(a, b, {}, random), PrimitiveSet(), {}, random));
            }
            return children;
        };
        EXPECT_EQ(offspring(5u), offspring(5u));
        EXPECT_NE(offspring(5u), offspring(6u));
    }

    TEST(RgpSelection, TournamentPrefersLowFitnessAndBreaksTiesByIndex)
    {
        const std::vector<double> fitness{900.0, 700.0, 800.0, 700.0, 1000.0};
        Random random(1u);
        // A tournament as large as 200 draws sees every individual, so the best (lowest index of the ties) wins.
        for (int i = 0; i < 20; ++i)
        {
            EXPECT_EQ(tournamentSelect(fitness, 200u, random), 1u);
        }
        // Size 1 is uniform selection: every index appears.
        std::set<std::size_t> seen;
        for (int i = 0; i < 500; ++i)
        {
            seen.insert(tournamentSelect(fitness, 1u, random));
        }
        EXPECT_EQ(seen.size(), fitness.size());
        // Size 5 picks the worst individual far less often than uniform selection would.
        std::size_t worst = 0u;
        for (int i = 0; i < 1000; ++i)
        {
            worst += tournamentSelect(fitness, 5u, random) == 4u ? 1u : 0u;
        }
        EXPECT_LT(worst, 20u);
        EXPECT_THROW(tournamentSelect({}, 5u, random), std::invalid_argument);
        EXPECT_EQ(rankByFitness(fitness), (std::vector<std::size_t>{1u, 3u, 2u, 0u, 4u}));
    }
}  // namespace
