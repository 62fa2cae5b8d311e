// The byte-budgeted LRU scene cache: recency, eviction, counters, and that eviction never frees a value in use.
#include <gtest/gtest.h>

#include "gitstar/server/LruByteCache.h"

using gitstar::server::LruByteCache;

TEST(ServiceLruCache, GetCountsHitsAndMisses)
{
    LruByteCache<int> cache(100);
    EXPECT_EQ(cache.get("a"), nullptr);
    cache.put("a", std::make_shared<const int>(1), 10);
    auto value = cache.get("a");
    ASSERT_NE(value, nullptr);
    EXPECT_EQ(*value, 1);
    const auto stats = cache.statistics();
    EXPECT_EQ(stats.hits, 1u);
    EXPECT_EQ(stats.misses, 1u);
    EXPECT_EQ(stats.entries, 1u);
    EXPECT_EQ(stats.bytes, 10u);
}

TEST(ServiceLruCache, PutIsIdempotent)
{
    LruByteCache<int> cache(100);
    auto [first, present1] = cache.put("a", std::make_shared<const int>(1), 10);
    auto [second, present2] = cache.put("a", std::make_shared<const int>(2), 10);
    EXPECT_FALSE(present1);
    EXPECT_TRUE(present2);
    EXPECT_EQ(first, second);
    EXPECT_EQ(*second, 1);
    EXPECT_EQ(cache.statistics().bytes, 10u);
}

TEST(ServiceLruCache, EvictsLeastRecentlyUsedToRespectTheBudget)
{
    LruByteCache<int> cache(30);
    cache.put("a", std::make_shared<const int>(1), 10);
    cache.put("b", std::make_shared<const int>(2), 10);
    cache.put("c", std::make_shared<const int>(3), 10);
    ASSERT_NE(cache.get("a"), nullptr);  // a is now the most recent; b is the oldest
    cache.put("d", std::make_shared<const int>(4), 10);
    EXPECT_EQ(cache.peek("b"), nullptr);
    EXPECT_NE(cache.peek("a"), nullptr);
    EXPECT_NE(cache.peek("c"), nullptr);
    EXPECT_NE(cache.peek("d"), nullptr);
    const auto stats = cache.statistics();
    EXPECT_EQ(stats.evictions, 1u);
    EXPECT_EQ(stats.entries, 3u);
    EXPECT_LE(stats.bytes, 30u);
}

TEST(ServiceLruCache, EvictionDoesNotFreeAValueInUse)
{
    LruByteCache<std::string> cache(10);
    cache.put("scene", std::make_shared<const std::string>("geometry"), 10);
    auto held = cache.get("scene");  // a running plan's reference
    cache.put("other", std::make_shared<const std::string>("x"), 10);
    EXPECT_EQ(cache.peek("scene"), nullptr);
    ASSERT_NE(held, nullptr);
    EXPECT_EQ(*held, "geometry");
    EXPECT_EQ(held.use_count(), 1);
}

TEST(ServiceLruCache, EraseAndList)
{
    LruByteCache<int> cache(100);
    cache.put("a", std::make_shared<const int>(1), 5);
    cache.put("b", std::make_shared<const int>(2), 7);
    auto listed = cache.list();
    ASSERT_EQ(listed.size(), 2u);
    EXPECT_EQ(listed.front().first, "b");
    EXPECT_TRUE(cache.erase("a"));
    EXPECT_FALSE(cache.erase("a"));
    EXPECT_EQ(cache.statistics().bytes, 7u);
}
