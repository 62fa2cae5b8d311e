#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace gitstar
{
    namespace rgp
    {
        /** The one source of randomness of a training run. std::mt19937_64 is specified bit-exactly by the
            standard, but std::uniform_*_distribution are not, so every mapping from raw draws to numbers here is
            our own and gives the same values with every standard library. The state can be saved and restored
            as text, which is what makes resuming a run bit-for-bit possible. */
        class Random
        {
        public:
            explicit Random(std::uint64_t seed = 1u) : engine_(seed) {}

            /** A raw 64-bit draw. */
            std::uint64_t next() { return engine_(); }

            /** Uniform in [0, 1): the top 53 bits of one draw. */
            double uniform01() { return static_cast<double>(engine_() >> 11u) * 0x1.0p-53; }

            /** Uniform in [low, high). */
            double uniform(double low, double high) { return low + (high - low) * uniform01(); }

            /** Uniform integer in [0, count); count must be positive. Unbiased (rejection of the top remainder). */
            std::uint64_t below(std::uint64_t count);

            /** Uniform integer in [low, high], both inclusive; requires low <= high. */
            std::uint64_t between(std::uint64_t low, std::uint64_t high) { return low + below(high - low + 1u); }

            /** True with probability p (p <= 0 never, p >= 1 always). */
            bool chance(double p) { return uniform01() < p; }

            /** The engine's state as text (the standard's operator<< format). */
            std::string state() const;

            /** Restores a state written by state(); throws std::invalid_argument if the text is not one. */
            void setState(const std::string &text);

            friend bool operator==(const Random &a, const Random &b) { return a.engine_ == b.engine_; }

            friend bool operator!=(const Random &a, const Random &b) { return !(a == b); }

        private:
            std::mt19937_64 engine_;
        };
    }  // namespace rgp
}  // namespace gitstar
