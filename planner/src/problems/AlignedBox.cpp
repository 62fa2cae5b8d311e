#include "gitstar/planner/problems/AlignedBox.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gitstar
{
    namespace problems
    {
        AlignedBox AlignedBox::fromCentre(const std::vector<double> &centre, const std::vector<double> &widths)
        {
            if (centre.size() != widths.size())
            {
                throw std::invalid_argument("AlignedBox: centre and widths differ in dimension");
            }
            AlignedBox box;
            box.lower.resize(centre.size());
            box.upper.resize(centre.size());
            for (std::size_t d = 0u; d < centre.size(); ++d)
            {
                box.lower[d] = centre[d] - 0.5 * widths[d];
                box.upper[d] = centre[d] + 0.5 * widths[d];
            }
            return box;
        }

        bool AlignedBox::contains(const double *x) const
        {
            for (std::size_t d = 0u; d < lower.size(); ++d)
            {
                if (x[d] < lower[d] || x[d] > upper[d])
                {
                    return false;
                }
            }
            return true;
        }

        bool AlignedBox::intersectsSegment(const double *a, const double *b) const
        {
            // Clip the parameter interval [0, 1] of a + t (b - a) against each slab; the segment meets the box iff
            // the interval stays non-empty.
            double entry = 0.0;
            double exit = 1.0;
            for (std::size_t d = 0u; d < lower.size(); ++d)
            {
                const double direction = b[d] - a[d];
                if (direction == 0.0)
                {
                    if (a[d] < lower[d] || a[d] > upper[d])
                    {
                        return false;
                    }
                    continue;
                }
                double tLower = (lower[d] - a[d]) / direction;
                double tUpper = (upper[d] - a[d]) / direction;
                if (tLower > tUpper)
                {
                    std::swap(tLower, tUpper);
                }
                entry = std::max(entry, tLower);
                exit = std::min(exit, tUpper);
                if (entry > exit)
                {
                    return false;
                }
            }
            return true;
        }
    }  // namespace problems
}  // namespace gitstar
