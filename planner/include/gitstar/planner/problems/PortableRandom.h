#pragma once

#include <cstdint>
#include <initializer_list>
#include <random>

namespace gitstar
{
    namespace problems
    {
        /** A random stream whose values are the same with every standard library and platform: std::mt19937_64
            and std::seed_seq are specified bit-exactly by the standard, while std::uniform_real_distribution is
            not, so the mapping to [0, 1) is our own (the top 53 bits of each 64-bit draw). */
        class PortableRandom
        {
        public:
            /** A stream determined by the given words (e.g. a problem tag, the dimension and a seed). */
            explicit PortableRandom(std::initializer_list<std::uint32_t> words)
            {
                std::seed_seq sequence(words);
                engine_.seed(sequence);
            }

            /** Uniform in [0, 1). */
            double uniform01() { return static_cast<double>(engine_() >> 11u) * 0x1.0p-53; }

            /** Uniform in [low, high). */
            double uniform(double low, double high) { return low + (high - low) * uniform01(); }

        private:
            std::mt19937_64 engine_;
        };
    }  // namespace problems
}  // namespace gitstar
