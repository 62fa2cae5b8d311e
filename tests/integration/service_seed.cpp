// PlanRequest.seed through the real gitstar-server: a seeded gitstar or eitstar plan finds the same solutions
// whatever else the server runs at the same time. Plans are time-bounded, so timing decides how many
// improvements arrive, and latest-wins streaming may coalesce some; the test therefore compares what both
// streams cover: the first solution (never coalesced) and the costs they have in common.
#include <algorithm>
#include <future>
#include <set>

#include <gtest/gtest.h>

#include "service_test_support.h"

using namespace gitstar;
using namespace gitstar::servicetest;

namespace
{
    std::vector<double> improvedCosts(Client &client, const std::string &planner, std::uint64_t seed)
    {
        auto request = problemRequest("dividing_walls", 4, 1.0, planner);
        request.set_seed(seed);
        std::vector<v1::PlanUpdate> updates;
        const auto status = client.plan(request, updates);
        EXPECT_TRUE(status.ok()) << status.error_message();
        if (!updates.empty())
        {
            // Our planners sample outside the space's counting sampler; the count must still be reported.
            EXPECT_GT(updates.back().statistics().samples(), 0u);
            // The FINAL update comes after the planner is cleared for its next request; its counts survive.
            EXPECT_GT(updates.back().statistics().iterations(), 0u);
        }
        std::vector<double> costs;
        for (const auto &update : updates)
        {
            if (update.kind() == v1::IMPROVED)
            {
                costs.push_back(update.cost());
            }
        }
        return costs;
    }

    /** Costs both sequences reached (at or above the larger of their last costs) that appear in both. */
    struct Overlap
    {
        std::size_t inRangeA{0};
        std::size_t inRangeB{0};
        std::size_t shared{0};
    };

    Overlap overlap(const std::vector<double> &a, const std::vector<double> &b)
    {
        Overlap result;
        if (a.empty() || b.empty())
        {
            return result;
        }
        const double floor = std::max(a.back(), b.back());
        std::set<double> inB;
        for (const double cost : b)
        {
            if (cost >= floor)
            {
                inB.insert(cost);
                ++result.inRangeB;
            }
        }
        for (const double cost : a)
        {
            if (cost >= floor)
            {
                ++result.inRangeA;
                result.shared += inB.count(cost);
            }
        }
        return result;
    }

    class ServiceSeed : public ::testing::TestWithParam<std::string>
    {
    };
}  // namespace

TEST_P(ServiceSeed, TheSameSeedGivesTheSameSolutionsAlongsideOtherPlans)
{
    ServerProcess server({"--workers", "2", "--queue-depth", "4"});
    ASSERT_TRUE(server.started());
    const std::string planner = GetParam();

    // First run next to an unseeded plan of the same planner; second and third runs side by side, so the
    // seeded runs land on different, reused workers while other plans draw random numbers.
    auto unseeded = std::async(std::launch::async, [&] { return improvedCosts(server.client(), planner, 0u); });
    const auto first = improvedCosts(server.client(), planner, 7u);
    unseeded.get();
    auto other = std::async(std::launch::async, [&] { return improvedCosts(server.client(), planner, 8u); });
    const auto second = improvedCosts(server.client(), planner, 7u);
    const auto differentSeed = other.get();

    ASSERT_FALSE(first.empty());
    ASSERT_FALSE(second.empty());
    ASSERT_FALSE(differentSeed.empty());
    EXPECT_EQ(first.front(), second.front()) << "the first solution of a seeded plan is reproducible";
    const Overlap same = overlap(first, second);
    // Every improvement comes from one sequence; only coalescing (a write still in flight) can hide one.
    EXPECT_GE(2 * same.shared, std::min(same.inRangeA, same.inRangeB))
        << same.shared << " shared of " << same.inRangeA << " and " << same.inRangeB;
    std::size_t prefix = 0;
    while (prefix < first.size() && prefix < second.size() && first[prefix] == second[prefix])
    {
        ++prefix;
    }
    RecordProperty("common_prefix", static_cast<int>(prefix));
    RecordProperty("shared_costs", static_cast<int>(same.shared));

    // The comparison can fail: another seed takes another course, with no cost in common.
    EXPECT_NE(differentSeed.front(), first.front());
    EXPECT_EQ(overlap(first, differentSeed).shared, 0u);
}

INSTANTIATE_TEST_SUITE_P(OurPlanners, ServiceSeed, ::testing::Values("gitstar", "eitstar"));
