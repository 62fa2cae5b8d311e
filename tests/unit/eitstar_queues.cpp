// The indexed heap, the forward queue's ε-selection (against a direct transcription of EIT*'s rule) and the
// reverse queue's order and admissible-cost tracking.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "gitstar/planner/informed/EitReverseKey.h"
#include "gitstar/planner/informed/ForwardQueue.h"
#include "gitstar/planner/informed/IndexedHeap.h"
#include "gitstar/planner/informed/ReverseQueue.h"

using namespace gitstar::informed;

namespace
{
    constexpr double kInf = std::numeric_limits<double>::infinity();

    struct ByValue
    {
        const std::vector<double> *values;
        bool operator()(std::uint32_t a, std::uint32_t b) const
        {
            return (*values)[a] < (*values)[b] || ((*values)[a] == (*values)[b] && a < b);
        }
    };

    /** EIT*'s selection rule, transcribed literally as a linear scan (the reference's approach). */
    ForwardQueue::Handle referenceFront(const ForwardQueue &queue, double inflation)
    {
        const auto &handles = queue.handles();
        double minLowerBound = kInf, minEstimate = kInf;
        ForwardQueue::Handle lowestBound = ForwardQueue::kNone, lowestEstimate = ForwardQueue::kNone;
        for (auto h : handles)
        {
            const auto &e = queue.element(h);
            if (lowestBound == ForwardQueue::kNone || e.lowerBound < minLowerBound ||
                (e.lowerBound == minLowerBound &&
                 std::tie(e.effort, h) < std::tie(queue.element(lowestBound).effort, lowestBound)))
            {
                minLowerBound = e.lowerBound;
                lowestBound = h;
            }
            if (lowestEstimate == ForwardQueue::kNone || e.estimate < minEstimate ||
                (e.estimate == minEstimate &&
                 std::tie(e.lowerBound, h) < std::tie(queue.element(lowestEstimate).lowerBound, lowestEstimate)))
            {
                minEstimate = e.estimate;
                lowestEstimate = h;
            }
        }
        const double threshold = std::isinf(inflation) ? kInf : inflation * minLowerBound;
        const double bound = std::isinf(inflation) ? kInf : inflation * minEstimate;
        ForwardQueue::Handle cheapest = ForwardQueue::kNone;
        for (auto h : handles)
        {
            const auto &e = queue.element(h);
            if (!(e.estimate <= bound))
            {
                continue;
            }
            if (cheapest == ForwardQueue::kNone ||
                std::tie(e.effort, e.lowerBound, h) <
                    std::tie(queue.element(cheapest).effort, queue.element(cheapest).lowerBound, cheapest))
            {
                cheapest = h;
            }
        }
        if (cheapest != ForwardQueue::kNone && queue.element(cheapest).estimate < threshold)
        {
            return cheapest;
        }
        if (minEstimate < threshold)
        {
            return lowestEstimate;
        }
        return lowestBound;
    }

    ForwardQueueElement element(StateId s, StateId t, double lb, double est, Effort eff)
    {
        ForwardQueueElement e;
        e.edge = Edge{s, t};
        e.lowerBound = lb;
        e.estimate = est;
        e.effort = eff;
        return e;
    }
}  // namespace

TEST(EitstarIndexedHeap, PopsInOrderAfterUpdatesAndRemovals)
{
    std::vector<double> values(200);
    IndexedHeap<ByValue> heap(ByValue{&values});
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (std::uint32_t i = 0; i < values.size(); ++i)
    {
        values[i] = uniform(rng);
        heap.push(i);
    }
    for (std::uint32_t i = 0; i < values.size(); i += 3)
    {
        values[i] = uniform(rng) * 2.0 - 0.5;
        heap.update(i);
    }
    for (std::uint32_t i = 1; i < values.size(); i += 5)
    {
        heap.remove(i);
        EXPECT_FALSE(heap.contains(i));
    }
    std::vector<double> popped;
    while (!heap.empty())
    {
        popped.push_back(values[heap.pop()]);
    }
    EXPECT_TRUE(std::is_sorted(popped.begin(), popped.end()));
    EXPECT_EQ(popped.size(), values.size() - 40u);
}

TEST(EitstarForwardQueue, InfiniteInflationIsEffortGreedyWithLowerBoundTies)
{
    ForwardQueue queue;
    queue.insert(element(0, 1, 1.0, 1.0, 50));
    const auto cheapTie = queue.insert(element(0, 2, 2.0, 2.0, 10));
    queue.insert(element(0, 3, 3.0, 3.0, 10));
    queue.insert(element(0, 4, 0.5, 0.5, 100));
    EXPECT_EQ(queue.front(kInf), cheapTie);
    EXPECT_DOUBLE_EQ(queue.minLowerBound(), 0.5);
}

TEST(EitstarForwardQueue, UnitInflationOrdersByLowerBound)
{
    ForwardQueue queue;
    queue.insert(element(0, 1, 1.0, 1.0, 5));
    const auto lowest = queue.insert(element(0, 2, 0.7, 0.7, 500));
    queue.insert(element(0, 3, 3.0, 3.0, 0));
    EXPECT_EQ(queue.front(1.0), lowest);
}

TEST(EitstarForwardQueue, FiniteInflationPicksCheapEdgeThatIsGoodEnough)
{
    ForwardQueue queue;
    queue.insert(element(0, 1, 1.0, 1.0, 100));
    const auto goodEnough = queue.insert(element(0, 2, 1.2, 1.2, 10));
    queue.insert(element(0, 3, 5.0, 5.0, 1));
    EXPECT_EQ(queue.front(1.5), goodEnough);
    EXPECT_EQ(queue.front(1.1), referenceFront(queue, 1.1));
}

TEST(EitstarForwardQueue, UnreachedTargetsFallBackToLowerBound)
{
    ForwardQueue queue;
    const auto a = queue.insert(element(0, 1, kInf, kInf, kUnknownEffort));
    queue.insert(element(0, 2, kInf, kInf, kUnknownEffort));
    EXPECT_EQ(queue.front(kInf), a);
    EXPECT_EQ(queue.front(1.0), a);
}

TEST(EitstarForwardQueue, MatchesTheReferenceRuleUnderRandomOperations)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::uniform_int_distribution<int> effort(0, 30);
    ForwardQueue queue;
    std::vector<ForwardQueue::Handle> live;
    const double inflations[] = {kInf, 1.0, 1.05, 1.5, 3.0};
    for (int step = 0; step < 3000; ++step)
    {
        const double r = uniform(rng);
        if (r < 0.5 || live.size() < 3u)
        {
            const StateId s = static_cast<StateId>(step % 97), t = static_cast<StateId>(step);
            const double lb = uniform(rng) < 0.1 ? kInf : std::round(uniform(rng) * 20.0) / 4.0;
            // Estimates are sometimes below the bound, to exercise every branch of the rule.
            const double est = lb + (uniform(rng) - 0.2) * 2.0;
            live.push_back(queue.insert(element(s, t, lb, est, static_cast<Effort>(effort(rng)))));
        }
        else if (r < 0.75)
        {
            const std::size_t i = static_cast<std::size_t>(uniform(rng) * live.size()) % live.size();
            const double lb = std::round(uniform(rng) * 20.0) / 4.0;
            queue.update(live[i], lb, lb + uniform(rng), static_cast<Effort>(effort(rng)));
        }
        else
        {
            const std::size_t i = static_cast<std::size_t>(uniform(rng) * live.size()) % live.size();
            queue.remove(live[i]);
            live[i] = live.back();
            live.pop_back();
        }
        for (double inflation : inflations)
        {
            ASSERT_EQ(queue.front(inflation), referenceFront(queue, inflation))
                << "step " << step << " inflation " << inflation;
        }
    }
}

TEST(EitstarForwardQueue, FindsAndListsElementsByEndpoint)
{
    ForwardQueue queue;
    const auto a = queue.insert(element(1, 2, 1.0, 1.0, 1));
    const auto b = queue.insert(element(1, 3, 1.0, 1.0, 1));
    const auto c = queue.insert(element(4, 3, 1.0, 1.0, 1));
    EXPECT_EQ(queue.find(Edge{1, 3}), b);
    EXPECT_EQ(queue.find(Edge{3, 1}), ForwardQueue::kNone);
    EXPECT_EQ(queue.outgoing(1).size(), 2u);
    EXPECT_EQ(queue.incoming(3).size(), 2u);
    queue.remove(b);
    EXPECT_EQ(queue.find(Edge{1, 3}), ForwardQueue::kNone);
    EXPECT_EQ(queue.incoming(3), std::vector<ForwardQueue::Handle>{c});
    EXPECT_EQ(queue.outgoing(1), std::vector<ForwardQueue::Handle>{a});
    queue.clear();
    EXPECT_TRUE(queue.empty());
    EXPECT_TRUE(queue.incoming(3).empty());
    EXPECT_EQ(queue.front(1.0), ForwardQueue::kNone);
}

TEST(EitstarReverseQueue, OrdersLexicographicallyAndTracksAdmissibleCost)
{
    for (bool leads : {true, false})
    {
        ReverseQueue queue(3u, leads);
        queue.insert(ReverseQueueElement{Edge{0, 1}, {{2.0, 1.0, 5.0}}, 2.0, 0.0, 1u});
        queue.insert(ReverseQueueElement{Edge{0, 2}, {{1.0, 0.5, 9.0}}, 1.0, 0.0, 1u});
        const auto h = queue.insert(ReverseQueueElement{Edge{0, 3}, {{1.0, 0.5, 3.0}}, 1.0, 0.0, 1u});
        EXPECT_EQ(queue.top(), h);
        EXPECT_DOUBLE_EQ(queue.minAdmissibleCost(), 1.0);
        queue.update(queue.find(Edge{0, 1}), {{0.5, 0.0, 0.0}}, 0.5);
        EXPECT_EQ(queue.pop().edge, (Edge{0, 1}));
        EXPECT_EQ(queue.pop().edge, (Edge{0, 3}));
        EXPECT_EQ(queue.find(Edge{0, 3}), ReverseQueue::kNone);
        EXPECT_EQ(queue.pop().edge, (Edge{0, 2}));
        EXPECT_TRUE(queue.empty());
        EXPECT_TRUE(std::isinf(queue.minAdmissibleCost()));
    }
}

TEST(EitstarReverseQueue, KeepsTheAdmissibleMinimumWhenTheKeyOrdersOtherwise)
{
    // A key that orders by effort only: the top is not the admissible minimum.
    ReverseQueue queue(1u, false);
    queue.insert(ReverseQueueElement{Edge{0, 1}, {{1.0, 0.0, 0.0}}, 5.0, 0.0, 1u});
    const auto cheap = queue.insert(ReverseQueueElement{Edge{0, 2}, {{9.0, 0.0, 0.0}}, 0.5, 0.0, 1u});
    queue.insert(ReverseQueueElement{Edge{0, 3}, {{4.0, 0.0, 0.0}}, 3.0, 0.0, 1u});
    EXPECT_EQ(queue.element(queue.top()).edge, (Edge{0, 1}));
    EXPECT_DOUBLE_EQ(queue.minAdmissibleCost(), 0.5);
    queue.remove(cheap);
    EXPECT_DOUBLE_EQ(queue.minAdmissibleCost(), 3.0);
    queue.update(queue.find(Edge{0, 1}), {{1.0, 0.0, 0.0}}, 0.25);
    EXPECT_DOUBLE_EQ(queue.minAdmissibleCost(), 0.25);
}

TEST(EitstarReverseKey, EitKeyIsAdmissibleCostThenCostToGoThenEffort)
{
    EitReverseKey key;
    ReverseEdgeTerms terms;
    terms.sourceCostToGo = 1.0;
    terms.edgeCost = 0.5;
    terms.targetCostToCome = 2.0;
    terms.sourceEffortToGo = 10.0;
    terms.edgeEffort = 4.0;
    terms.targetEffortToCome = 100.0;
    ReverseKeyValue value{};
    key.compute(terms, value);
    EXPECT_DOUBLE_EQ(value[0], 3.5);
    EXPECT_DOUBLE_EQ(value[0], terms.admissibleCost());
    EXPECT_DOUBLE_EQ(value[1], 1.5);
    EXPECT_DOUBLE_EQ(value[2], 114.0);
    EXPECT_TRUE(key.leadsWithAdmissibleCost());
    EXPECT_FALSE(key.needsPotential());
    EXPECT_FALSE(key.needsImportance());
    EXPECT_EQ(key.numComponents(), 3u);

    // Effort only breaks ties of the two cost components.
    ReverseQueue queue(key.numComponents(), key.leadsWithAdmissibleCost());
    ReverseEdgeTerms cheaper = terms;
    cheaper.edgeEffort = 1000.0;
    cheaper.edgeCost = 0.4;
    ReverseKeyValue cheaperValue{};
    key.compute(cheaper, cheaperValue);
    queue.insert(ReverseQueueElement{Edge{0, 1}, value, value[0], 0.0, 1u});
    queue.insert(ReverseQueueElement{Edge{0, 2}, cheaperValue, cheaperValue[0], 0.0, 1u});
    EXPECT_EQ(queue.pop().edge, (Edge{0, 2}));
}
