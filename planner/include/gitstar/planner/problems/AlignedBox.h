#pragma once

#include <vector>

namespace gitstar
{
    namespace problems
    {
        /** A closed axis-aligned hyperrectangle [lower, upper]. Containment is inclusive on every face, as the
            benchmark definitions require. */
        struct AlignedBox
        {
            std::vector<double> lower;
            std::vector<double> upper;

            /** The box with the given centre and full side widths (one per dimension). */
            static AlignedBox fromCentre(const std::vector<double> &centre, const std::vector<double> &widths);

            /** Dimension of the box. */
            unsigned int dimension() const { return static_cast<unsigned int>(lower.size()); }

            /** True if x (dimension() values) lies in the box or on its boundary. */
            bool contains(const double *x) const;

            /** True if x lies in the box or on its boundary. */
            bool contains(const std::vector<double> &x) const { return contains(x.data()); }

            /** True if the closed segment from a to b touches the closed box. Exact (slab test), not sampled. */
            bool intersectsSegment(const double *a, const double *b) const;
        };
    }  // namespace problems
}  // namespace gitstar
