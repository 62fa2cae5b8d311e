#include "gitstar/planner/scene/SegmentDistance.h"

#include <algorithm>

namespace gitstar
{
    namespace scene
    {
        namespace
        {
            double clamp01(double x)
            {
                return std::min(1.0, std::max(0.0, x));
            }
        }  // namespace

        double segmentDistanceSquared(const Eigen::Vector3d &p1, const Eigen::Vector3d &q1, const Eigen::Vector3d &p2,
                                      const Eigen::Vector3d &q2)
        {
            // Minimise |p1 + s d1 - p2 - t d2|^2 over s, t in [0, 1]: solve the unclamped 2x2 system, clamp s,
            // recompute t for that s and, if t leaves [0, 1], clamp t and recompute s.
            constexpr double tiny = 1e-20;
            const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
            const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
            double s = 0.0, t = 0.0;
            if (a <= tiny && e <= tiny)
            {
                return r.squaredNorm();
            }
            if (a <= tiny)
            {
                t = clamp01(f / e);
            }
            else
            {
                const double c = d1.dot(r);
                if (e <= tiny)
                {
                    s = clamp01(-c / a);
                }
                else
                {
                    const double b = d1.dot(d2);
                    const double denominator = a * e - b * b;
                    s = denominator > tiny * a * e ? clamp01((b * f - c * e) / denominator) : 0.0;
                    t = (b * s + f) / e;
                    if (t < 0.0)
                    {
                        t = 0.0;
                        s = clamp01(-c / a);
                    }
                    else if (t > 1.0)
                    {
                        t = 1.0;
                        s = clamp01((b - c) / a);
                    }
                }
            }
            return (p1 + s * d1 - p2 - t * d2).squaredNorm();
        }
    }  // namespace scene
}  // namespace gitstar
