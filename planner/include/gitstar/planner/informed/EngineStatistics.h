#pragma once

#include <atomic>
#include <cstdint>
#include <limits>

namespace gitstar
{
    namespace informed
    {
        /** Counters that another thread (e.g. ompl::tools::Benchmark's progress poller) may read during solve.
            Only the planning thread writes, so writes are plain relaxed stores, not read-modify-write. */
        class EngineStatistics
        {
        public:
            struct Counter
            {
                std::atomic<std::uint64_t> value{0u};
                void set(std::uint64_t v) { value.store(v, std::memory_order_relaxed); }
                void increment() { set(get() + 1u); }
                std::uint64_t get() const { return value.load(std::memory_order_relaxed); }
            };

            Counter iterations;
            /** Sampled states that were validity-checked (upstream's "state collision checks"). */
            Counter sampledStateChecks;
            /** Interior states checked on edges, sparse and full. */
            Counter edgeStateChecks;
            /** Edges checked at full resolution and found valid (upstream's "edge collision checks"). */
            Counter fullyCheckedEdges;
            Counter nearestNeighbourCalls;
            Counter batches;
            Counter reverseRestarts;
            std::atomic<double> bestCost{std::numeric_limits<double>::infinity()};

            void reset()
            {
                iterations.set(0u);
                sampledStateChecks.set(0u);
                edgeStateChecks.set(0u);
                fullyCheckedEdges.set(0u);
                nearestNeighbourCalls.set(0u);
                batches.set(0u);
                reverseRestarts.set(0u);
                bestCost.store(std::numeric_limits<double>::infinity(), std::memory_order_relaxed);
            }
        };
    }  // namespace informed
}  // namespace gitstar
