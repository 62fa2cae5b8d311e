#pragma once

#include <cstdint>
#include <vector>

#include "gitstar/planner/problems/BoxWorld.h"

namespace gitstar
{
    namespace problems
    {
        /** Decides, deterministically and independently of OMPL's RNG, whether a start and a goal are connected in
            a BoxWorld without anti-obstacles.

            It runs a bidirectional RRT-Connect with our portable random stream, brute-force nearest neighbours
            and exact segment-box tests (no sampling along edges). "Connected" is therefore a proof: the path it
            found is free everywhere, so it is also valid at any discrete checking resolution. "Not connected"
            means only that no path was found within the iteration limit; callers treat such layouts as
            unsolvable, which is deterministic because the whole search is. */
        class ExactConnectivityCheck
        {
        public:
            struct Options
            {
                /** Extension steps are at most this fraction of the space's maximum extent (OMPL's RRT-Connect
                    default range). */
                double rangeFraction{0.2};
                /** Number of samples drawn before giving up. */
                unsigned int maxIterations{4000u};
                /** Seed of the sampling stream. */
                std::uint32_t seed{1u};
            };

            explicit ExactConnectivityCheck(const BoxWorld &world) : ExactConnectivityCheck(world, Options{}) {}

            ExactConnectivityCheck(const BoxWorld &world, Options options);

            /** True if a free path from start to goal was found. Throws std::invalid_argument if the world has
                anti-obstacles, which the exact segment test does not model. */
            bool connects(const std::vector<double> &start, const std::vector<double> &goal) const;

            /** True if the closed segment a-b is inside the bounds and touches no obstacle. */
            bool isSegmentFree(const double *a, const double *b) const;

        private:
            const BoxWorld &world_;
            Options options_;
            std::vector<AlignedBox> obstacles_;
        };
    }  // namespace problems
}  // namespace gitstar
