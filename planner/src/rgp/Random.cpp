#include "gitstar/planner/rgp/Random.h"

#include <limits>
#include <sstream>
#include <stdexcept>

namespace gitstar
{
    namespace rgp
    {
        std::uint64_t Random::below(std::uint64_t count)
        {
            if (count == 0u)
            {
                throw std::invalid_argument("Random::below: count must be positive");
            }
            // Draws at or above `limit` would make the low residues more likely than the high ones.
            const std::uint64_t limit =
                std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % count;
            std::uint64_t draw = engine_();
            while (draw >= limit)
            {
                draw = engine_();
            }
            return draw % count;
        }

        std::string Random::state() const
        {
            std::ostringstream stream;
            stream << engine_;
            return stream.str();
        }

        void Random::setState(const std::string &text)
        {
            std::istringstream stream(text);
            std::mt19937_64 engine;
            stream >> engine;
            if (stream.fail())
            {
                throw std::invalid_argument("Random::setState: not a std::mt19937_64 state");
            }
            engine_ = engine;
        }
    }  // namespace rgp
}  // namespace gitstar
