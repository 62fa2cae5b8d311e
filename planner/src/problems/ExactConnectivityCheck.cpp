#include "gitstar/planner/problems/ExactConnectivityCheck.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "gitstar/planner/problems/PortableRandom.h"

namespace gitstar
{
    namespace problems
    {
        namespace
        {
            enum class Growth
            {
                Trapped,
                Advanced,
                Reached
            };

            /** One tree of the bidirectional search; nodes stored flat, dimension values each. */
            class Tree
            {
            public:
                explicit Tree(unsigned int dimension) : dimension_(dimension) {}

                void add(const double *x) { nodes_.insert(nodes_.end(), x, x + dimension_); }

                const double *node(std::size_t i) const { return nodes_.data() + i * dimension_; }

                std::size_t size() const { return nodes_.size() / dimension_; }

                const double *nearest(const double *x) const
                {
                    std::size_t best = 0u;
                    double bestDistance = std::numeric_limits<double>::infinity();
                    for (std::size_t i = 0u; i < size(); ++i)
                    {
                        const double *candidate = node(i);
                        double distance = 0.0;
                        for (unsigned int d = 0u; d < dimension_ && distance < bestDistance; ++d)
                        {
                            const double delta = candidate[d] - x[d];
                            distance += delta * delta;
                        }
                        if (distance < bestDistance)
                        {
                            bestDistance = distance;
                            best = i;
                        }
                    }
                    return node(best);
                }

            private:
                unsigned int dimension_;
                std::vector<double> nodes_;
            };
        }  // namespace

        ExactConnectivityCheck::ExactConnectivityCheck(const BoxWorld &world, Options options)
            : world_(world), options_(options)
        {
            for (std::size_t i = 0u; i < world.obstacleCount(); ++i)
            {
                obstacles_.push_back(world.obstacle(i));
            }
        }

        bool ExactConnectivityCheck::isSegmentFree(const double *a, const double *b) const
        {
            // The bounds are a box, hence convex: both endpoints inside means the whole segment is.
            if (!world_.isInBounds(a) || !world_.isInBounds(b))
            {
                return false;
            }
            for (const AlignedBox &box : obstacles_)
            {
                if (box.intersectsSegment(a, b))
                {
                    return false;
                }
            }
            return true;
        }

        bool ExactConnectivityCheck::connects(const std::vector<double> &start, const std::vector<double> &goal) const
        {
            if (world_.antiObstacleCount() != 0u)
            {
                throw std::invalid_argument("ExactConnectivityCheck: worlds with anti-obstacles are not supported");
            }
            const unsigned int n = world_.dimension();
            if (!world_.isValid(start.data()) || !world_.isValid(goal.data()))
            {
                return false;
            }
            if (isSegmentFree(start.data(), goal.data()))
            {
                return true;
            }

            double extent = 0.0;
            for (unsigned int d = 0u; d < n; ++d)
            {
                const double side = world_.upperBounds()[d] - world_.lowerBounds()[d];
                extent += side * side;
            }
            const double range = options_.rangeFraction * std::sqrt(extent);

            std::vector<double> candidate(n);
            // Steps from tree towards target by at most range; adds and reports the new node.
            auto extend = [&](Tree &tree, const double *target)
            {
                const double *near = tree.nearest(target);
                double distance = 0.0;
                for (unsigned int d = 0u; d < n; ++d)
                {
                    distance += (target[d] - near[d]) * (target[d] - near[d]);
                }
                distance = std::sqrt(distance);
                const bool reaches = distance <= range;
                const double fraction = reaches ? 1.0 : range / distance;
                for (unsigned int d = 0u; d < n; ++d)
                {
                    candidate[d] = near[d] + fraction * (target[d] - near[d]);
                }
                if (!isSegmentFree(near, candidate.data()))
                {
                    return Growth::Trapped;
                }
                tree.add(candidate.data());
                return reaches ? Growth::Reached : Growth::Advanced;
            };

            Tree startTree(n);
            Tree goalTree(n);
            startTree.add(start.data());
            goalTree.add(goal.data());
            Tree *grown = &startTree;
            Tree *other = &goalTree;

            PortableRandom random({0x52524343u, n, options_.seed});
            std::vector<double> sample(n);
            std::vector<double> target(n);
            for (unsigned int iteration = 0u; iteration < options_.maxIterations; ++iteration)
            {
                for (unsigned int d = 0u; d < n; ++d)
                {
                    sample[d] = random.uniform(world_.lowerBounds()[d], world_.upperBounds()[d]);
                }
                if (extend(*grown, sample.data()) != Growth::Trapped)
                {
                    const double *added = grown->node(grown->size() - 1u);
                    target.assign(added, added + n);
                    Growth growth = Growth::Advanced;
                    while (growth == Growth::Advanced)
                    {
                        growth = extend(*other, target.data());
                    }
                    if (growth == Growth::Reached)
                    {
                        return true;
                    }
                }
                std::swap(grown, other);
            }
            return false;
        }
    }  // namespace problems
}  // namespace gitstar
