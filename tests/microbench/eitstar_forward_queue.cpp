// The forward queue's front under EIT*'s ε rule against large queues, next to the reference implementation's
// linear scan. Each iteration changes one element's keys (as the searches do between two selections) and then
// asks for the front.
//   bench_eitstar_forward_queue --benchmark_filter=Front
#include <benchmark/benchmark.h>

#include <limits>
#include <random>
#include <vector>

#include "gitstar/planner/informed/ForwardQueue.h"

using namespace gitstar::informed;

namespace
{
    struct Fixture
    {
        ForwardQueue queue;
        std::vector<ForwardQueue::Handle> handles;
        std::mt19937 rng{1};
        std::uniform_real_distribution<double> uniform{0.0, 1.0};

        explicit Fixture(std::size_t size)
        {
            for (std::size_t i = 0; i < size; ++i)
            {
                ForwardQueueElement element;
                element.edge = Edge{static_cast<StateId>(i % 1000u), static_cast<StateId>(i)};
                element.lowerBound = 1.0 + uniform(rng);
                element.estimate = element.lowerBound;  // path length: estimate == bound
                element.effort = static_cast<Effort>(uniform(rng) * 1e5);
                handles.push_back(queue.insert(element));
            }
        }

        void perturb()
        {
            const ForwardQueue::Handle h = handles[rng() % handles.size()];
            const double lb = 1.0 + uniform(rng);
            queue.update(h, lb, lb, static_cast<Effort>(uniform(rng) * 1e5));
        }
    };

    /** The reference's approach: scan every element for the three minima the rule needs. */
    ForwardQueue::Handle linearScanFront(const ForwardQueue &queue, double inflation)
    {
        double minLb = std::numeric_limits<double>::infinity(), minEst = minLb;
        ForwardQueue::Handle lowestLb = ForwardQueue::kNone, lowestEst = ForwardQueue::kNone;
        for (const auto h : queue.handles())
        {
            const auto &e = queue.element(h);
            if (e.lowerBound < minLb)
            {
                minLb = e.lowerBound;
                lowestLb = h;
            }
            if (e.estimate < minEst)
            {
                minEst = e.estimate;
                lowestEst = h;
            }
        }
        const double threshold = inflation * minLb, bound = inflation * minEst;
        ForwardQueue::Handle cheapest = ForwardQueue::kNone;
        for (const auto h : queue.handles())
        {
            const auto &e = queue.element(h);
            if (e.estimate <= bound && (cheapest == ForwardQueue::kNone || e.effort < queue.element(cheapest).effort))
            {
                cheapest = h;
            }
        }
        if (cheapest != ForwardQueue::kNone && queue.element(cheapest).estimate < threshold)
        {
            return cheapest;
        }
        return minEst < threshold ? lowestEst : lowestLb;
    }

    void runFront(benchmark::State &state, double inflation, bool linear)
    {
        Fixture fixture(static_cast<std::size_t>(state.range(0)));
        for (auto _ : state)
        {
            fixture.perturb();
            benchmark::DoNotOptimize(linear ? linearScanFront(fixture.queue, inflation)
                                            : fixture.queue.front(inflation));
        }
        state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
    }

    void BM_InsertRemove(benchmark::State &state)
    {
        Fixture fixture(static_cast<std::size_t>(state.range(0)));
        std::size_t next = 0u;
        for (auto _ : state)
        {
            const auto h = fixture.queue.front(std::numeric_limits<double>::infinity());
            ForwardQueueElement element = fixture.queue.element(h);
            fixture.queue.remove(h);
            element.lowerBound += 0.5;
            element.estimate = element.lowerBound;
            element.effort += static_cast<Effort>(++next % 1000u);
            fixture.queue.insert(element);
        }
    }
}  // namespace

constexpr double kInfinity = std::numeric_limits<double>::infinity();
BENCHMARK_CAPTURE(runFront, FrontEpsInfinite, kInfinity, false)->Range(1 << 10, 1 << 20);
BENCHMARK_CAPTURE(runFront, FrontEpsOne, 1.0, false)->Range(1 << 10, 1 << 20);
BENCHMARK_CAPTURE(runFront, FrontEps1_01, 1.01, false)->Range(1 << 10, 1 << 20);
BENCHMARK_CAPTURE(runFront, FrontLinearScanEpsInfinite, kInfinity, true)->Range(1 << 10, 1 << 20);
BENCHMARK(BM_InsertRemove)->Range(1 << 10, 1 << 20);
