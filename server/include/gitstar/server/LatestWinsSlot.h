#pragma once

#include <cstddef>
#include <mutex>
#include <optional>

namespace gitstar
{
    namespace server
    {
        /** The one-write-in-flight rule of a gRPC stream, with coalescing. A producer offers values; if no write
            is in flight the value becomes the in-flight one and the producer must start writing it. Otherwise the
            value replaces the pending one, so at most one value ever waits and nothing grows while the network
            is slow. The final value is never replaced and never dropped: once offered, later offers are ignored.

            Thread-safe. The in-flight value stays at a stable address until writeDone() is called, as gRPC's
            StartWrite requires. */
        template <typename T>
        class LatestWinsSlot
        {
        public:
            /** Offers a value. Returns the value to write now, or nullptr if a write is in flight (the value then
                waits as the pending one) or the slot is closed. */
            const T *offer(T value, bool isFinal)
            {
                std::lock_guard<std::mutex> lock(mutex_);
                if (closed_ || finalOffered_)
                {
                    ++dropped_;
                    return nullptr;
                }
                finalOffered_ = isFinal;
                if (writing_)
                {
                    if (pending_)
                    {
                        ++replaced_;
                    }
                    pending_ = std::move(value);
                    pendingIsFinal_ = isFinal;
                    return nullptr;
                }
                writing_ = true;
                inFlight_ = std::move(value);
                inFlightIsFinal_ = isFinal;
                return &*inFlight_;
            }

            /** The in-flight write finished. Returns the next value to write, or nullptr when nothing waits. */
            const T *writeDone()
            {
                std::lock_guard<std::mutex> lock(mutex_);
                if (!pending_ || closed_)
                {
                    writing_ = false;
                    lastWrittenWasFinal_ = inFlightIsFinal_;
                    return nullptr;
                }
                inFlight_ = std::move(pending_);
                inFlightIsFinal_ = pendingIsFinal_;
                pending_.reset();
                pendingIsFinal_ = false;
                return &*inFlight_;
            }

            /** Refuses all later offers (the stream broke or finished). */
            void close()
            {
                std::lock_guard<std::mutex> lock(mutex_);
                closed_ = true;
                pending_.reset();
            }

            /** True once the final value has been written completely (writeDone after it). */
            bool finalWritten() const
            {
                std::lock_guard<std::mutex> lock(mutex_);
                return lastWrittenWasFinal_ && !writing_;
            }

            /** True if the value currently in flight is the final one. */
            bool inFlightIsFinal() const
            {
                std::lock_guard<std::mutex> lock(mutex_);
                return writing_ && inFlightIsFinal_;
            }

            bool writing() const
            {
                std::lock_guard<std::mutex> lock(mutex_);
                return writing_;
            }

            /** How many pending values were superseded before they could be written. */
            std::size_t replacedCount() const
            {
                std::lock_guard<std::mutex> lock(mutex_);
                return replaced_;
            }

            /** How many offers came after the final one or after close(). */
            std::size_t droppedCount() const
            {
                std::lock_guard<std::mutex> lock(mutex_);
                return dropped_;
            }

        private:
            mutable std::mutex mutex_;
            std::optional<T> inFlight_;
            std::optional<T> pending_;
            bool inFlightIsFinal_{false};
            bool pendingIsFinal_{false};
            bool writing_{false};
            bool finalOffered_{false};
            bool lastWrittenWasFinal_{false};
            bool closed_{false};
            std::size_t replaced_{0};
            std::size_t dropped_{0};
        };
    }  // namespace server
}  // namespace gitstar
