// The latest-wins slot: one write in flight, newer values replace pending ones, the final value is never lost.
#include <atomic>
#include <thread>

#include <gtest/gtest.h>

#include "gitstar/server/LatestWinsSlot.h"

using gitstar::server::LatestWinsSlot;

TEST(ServiceLatestWinsSlot, FirstOfferIsWrittenAtOnce)
{
    LatestWinsSlot<int> slot;
    const int *write = slot.offer(1, false);
    ASSERT_NE(write, nullptr);
    EXPECT_EQ(*write, 1);
    EXPECT_TRUE(slot.writing());
    EXPECT_EQ(slot.writeDone(), nullptr);
    EXPECT_FALSE(slot.writing());
}

TEST(ServiceLatestWinsSlot, OffersDuringAWriteCoalesceToTheNewest)
{
    LatestWinsSlot<int> slot;
    ASSERT_NE(slot.offer(1, false), nullptr);
    EXPECT_EQ(slot.offer(2, false), nullptr);
    EXPECT_EQ(slot.offer(3, false), nullptr);
    EXPECT_EQ(slot.offer(4, false), nullptr);
    const int *next = slot.writeDone();
    ASSERT_NE(next, nullptr);
    EXPECT_EQ(*next, 4);
    EXPECT_EQ(slot.replacedCount(), 2u);
    EXPECT_EQ(slot.writeDone(), nullptr);
}

TEST(ServiceLatestWinsSlot, FinalIsNeverReplacedAndLaterOffersAreDropped)
{
    LatestWinsSlot<int> slot;
    ASSERT_NE(slot.offer(1, false), nullptr);
    EXPECT_EQ(slot.offer(99, true), nullptr);
    EXPECT_EQ(slot.offer(5, false), nullptr);
    EXPECT_EQ(slot.droppedCount(), 1u);
    EXPECT_FALSE(slot.inFlightIsFinal());
    const int *next = slot.writeDone();
    ASSERT_NE(next, nullptr);
    EXPECT_EQ(*next, 99);
    EXPECT_TRUE(slot.inFlightIsFinal());
    EXPECT_EQ(slot.writeDone(), nullptr);
    EXPECT_TRUE(slot.finalWritten());
}

TEST(ServiceLatestWinsSlot, ClosedSlotRefusesEverything)
{
    LatestWinsSlot<int> slot;
    ASSERT_NE(slot.offer(1, false), nullptr);
    slot.close();
    EXPECT_EQ(slot.offer(2, true), nullptr);
    EXPECT_EQ(slot.writeDone(), nullptr);
    EXPECT_FALSE(slot.finalWritten());
}

// A producer offering as fast as it can against a slow "network": the pending value never grows beyond one,
// the writer always sees increasing values, and the last value written is the final one.
TEST(ServiceLatestWinsSlot, ConcurrentProducerAndWriterKeepOrderAndFinal)
{
    LatestWinsSlot<int> slot;
    std::atomic<const int *> toWrite{nullptr};
    std::atomic<bool> producerDone{false};
    constexpr int kFinal = 100000;
    std::thread producer(
        [&]
        {
            for (int i = 1; i <= kFinal; ++i)
            {
                if (const int *write = slot.offer(i, i == kFinal))
                {
                    toWrite.store(write);
                }
            }
            producerDone = true;
        });
    int last = 0;
    int written = 0;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!slot.finalWritten() && std::chrono::steady_clock::now() < until)
    {
        const int *write = toWrite.exchange(nullptr);
        while (write != nullptr)
        {
            EXPECT_GT(*write, last);
            last = *write;
            ++written;
            write = slot.writeDone();
        }
        std::this_thread::yield();
    }
    producer.join();
    EXPECT_TRUE(slot.finalWritten());
    EXPECT_EQ(last, kFinal);
    EXPECT_LE(written, kFinal);
}
