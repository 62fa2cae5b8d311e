#pragma once

#include <cstdint>

namespace gitstar
{
    namespace informed
    {
        /** The user-settable knobs of the engine, with EIT*'s upstream defaults. */
        struct EngineParameters
        {
            /** Valid samples per batch. */
            unsigned int batchSize{100u};
            /** η in the k-nearest / r-disc connection formulas. */
            double radiusFactor{1.001};
            /** k-nearest (true) or r-disc (false) neighbourhoods. */
            bool useKNearest{true};
            /** Remove states that cannot improve the solution before each batch. */
            bool usePruning{true};
            /** Report the forward-tree state closest to the goal when no exact solution exists. */
            bool trackApproximateSolutions{true};
            /** Goals drawn from a sampleable goal region. */
            unsigned int maxNumGoals{1u};
            /** n_0: checks per edge at the coarsest sparse level; the level grows as n <- 2n + 1. */
            unsigned int initialNumSparseCollisionChecks{1u};
            /** Make every start a neighbour of every goal, whatever the neighbourhood. Not in the reference EIT*:
                it costs one sparse check per start-goal pair per batch (a blocked straight line fails at once) and
                makes an unobstructed straight line the first solution, as BIT* and AIT* find it. */
            bool connectStartsToGoals{true};
            /** Non-zero: samples come from an RNG seeded with this for every problem, so a run is reproducible
                in any process (see RandomGeometricGraph::setSeed). 0: OMPL's process-seeded samplers. */
            std::uint32_t seed{0u};
        };
    }  // namespace informed
}  // namespace gitstar
