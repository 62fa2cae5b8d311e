#include "gitstar/planner/problems/RandomRectangles.h"

#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

#include "gitstar/planner/problems/BoxWorld.h"
#include "gitstar/planner/problems/ExactConnectivityCheck.h"
#include "gitstar/planner/problems/PaperBudget.h"
#include "gitstar/planner/problems/PortableRandom.h"

namespace gitstar
{
    namespace problems
    {
        namespace
        {
            std::uint32_t variantTag(RandomRectanglesVariant variant)
            {
                return variant == RandomRectanglesVariant::Paper ? 0x52520001u : 0x52520002u;
            }

            std::shared_ptr<BoxWorld> makeWorld(RandomRectanglesVariant variant, unsigned int n, std::uint32_t seed)
            {
                auto world = std::make_shared<BoxWorld>(BoxWorld::unitHypercube(n));
                for (const AlignedBox &box : randomRectanglesLayout(variant, n, seed))
                {
                    world->addObstacle(box);
                }
                return world;
            }

            /** The solvable seeds found so far for one (variant, dimension), and the next candidate to try. */
            struct SeedScan
            {
                std::vector<std::uint32_t> solvable;
                std::uint32_t nextCandidate{1u};
            };

            /** Process-wide memo of seed scans. It is the one piece of shared state in the problems module: the
                scan is deterministic, so caching it changes only how long makeProblem takes, never its result. */
            class SeedScanCache
            {
            public:
                std::uint32_t seedOf(RandomRectanglesVariant variant, unsigned int n, unsigned int instance)
                {
                    std::lock_guard<std::mutex> lock(mutex_);
                    SeedScan &scan = scans_[{variantTag(variant), n}];
                    const std::uint32_t lastCandidate = 100u + 20u * instance;
                    while (scan.solvable.size() < instance && scan.nextCandidate <= lastCandidate)
                    {
                        const std::uint32_t candidate = scan.nextCandidate++;
                        if (isRandomRectanglesSeedSolvable(variant, n, candidate))
                        {
                            scan.solvable.push_back(candidate);
                        }
                    }
                    if (scan.solvable.size() < instance)
                    {
                        throw std::invalid_argument("instance: only " + std::to_string(scan.solvable.size()) +
                                                    " solvable layouts among the first " +
                                                    std::to_string(lastCandidate) + " seeds");
                    }
                    return scan.solvable[instance - 1u];
                }

            private:
                std::mutex mutex_;
                std::map<std::pair<std::uint32_t, unsigned int>, SeedScan> scans_;
            };
        }  // namespace

        RandomRectanglesSizes randomRectanglesSizes(RandomRectanglesVariant variant, unsigned int n)
        {
            if (variant == RandomRectanglesVariant::Pdt)
            {
                return {35u, 0.1, 0.2};
            }
            if (n <= 3u)
            {
                return {30u, 0.1, 0.2};
            }
            if (n <= 7u)
            {
                return {30u, 0.1, 1.0};
            }
            if (n <= 15u)
            {
                return {30u, 0.1, 2.0};
            }
            return {30u, 0.5, 1.5};
        }

        std::vector<double> randomRectanglesStart(unsigned int n)
        {
            return std::vector<double>(n, 0.4);
        }

        std::vector<double> randomRectanglesGoal(unsigned int n)
        {
            return std::vector<double>(n, 0.9);
        }

        std::vector<AlignedBox> randomRectanglesLayout(RandomRectanglesVariant variant, unsigned int n,
                                                       std::uint32_t seed)
        {
            const RandomRectanglesSizes sizes = randomRectanglesSizes(variant, n);
            const std::vector<double> start = randomRectanglesStart(n);
            const std::vector<double> goal = randomRectanglesGoal(n);
            PortableRandom random({variantTag(variant), n, seed});

            std::vector<AlignedBox> boxes;
            std::vector<double> centre(n);
            std::vector<double> widths(n);
            while (boxes.size() < sizes.boxCount)
            {
                for (double &c : centre)
                {
                    c = random.uniform01();
                }
                for (double &w : widths)
                {
                    w = random.uniform(sizes.minSide, sizes.maxSide);
                }
                AlignedBox box = AlignedBox::fromCentre(centre, widths);
                if (!box.contains(start) && !box.contains(goal))
                {
                    boxes.push_back(std::move(box));
                }
            }
            return boxes;
        }

        bool isRandomRectanglesSeedSolvable(RandomRectanglesVariant variant, unsigned int n, std::uint32_t seed)
        {
            const auto world = makeWorld(variant, n, seed);
            ExactConnectivityCheck::Options options;
            options.seed = seed;
            return ExactConnectivityCheck(*world, options).connects(randomRectanglesStart(n), randomRectanglesGoal(n));
        }

        std::uint32_t solvableRandomRectanglesSeed(RandomRectanglesVariant variant, unsigned int n,
                                                   unsigned int instance)
        {
            if (instance == 0u)
            {
                throw std::invalid_argument("instance: must be at least 1");
            }
            static SeedScanCache cache;
            return cache.seedOf(variant, n, instance);
        }

        std::shared_ptr<const BoxProblem> makeRandomRectangles(RandomRectanglesVariant variant, unsigned int n,
                                                               unsigned int instance, double resolution)
        {
            const std::uint32_t seed = solvableRandomRectanglesSeed(variant, n, instance);
            const bool paper = variant == RandomRectanglesVariant::Paper;

            BoxProblemDefinition definition;
            definition.name = paper ? "random_rectangles" : "random_rectangles_pdt";
            definition.label = (paper ? "RR-R" : "RRP-R") + std::to_string(n) + "#" + std::to_string(instance);
            definition.world = makeWorld(variant, n, seed);
            definition.start = randomRectanglesStart(n);
            definition.goal = randomRectanglesGoal(n);
            definition.budget = paperBudget(n, 0.2, 1.5);
            definition.resolution = resolution;
            return std::make_shared<const BoxProblem>(std::move(definition));
        }
    }  // namespace problems
}  // namespace gitstar
