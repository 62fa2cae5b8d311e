// Scene build time and memory for a 100k-triangle mesh (hash plus FCL BVH), and arm checks against it.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <fstream>
#include <random>

#include "gitstar/planner/robot/BuiltinArm.h"
#include "gitstar/planner/robot/ChainCollisionChecker.h"
#include "gitstar/planner/scene/FclGeometry.h"

namespace
{
    using namespace gitstar;

    /** A wavy 2 m x 2 m terrain of 224 x 224 quads (100,352 triangles) around z = -0.1. */
    scene::SceneObject terrain()
    {
        constexpr int n = 224;
        scene::Mesh mesh;
        for (int i = 0; i <= n; ++i)
        {
            for (int j = 0; j <= n; ++j)
            {
                const double x = -1.0 + 2.0 * i / n, y = -1.0 + 2.0 * j / n;
                mesh.vertices.emplace_back(x, y, -0.1 + 0.02 * std::sin(7 * x) * std::cos(5 * y));
            }
        }
        for (int i = 0; i < n; ++i)
        {
            for (int j = 0; j < n; ++j)
            {
                const int a = i * (n + 1) + j, b = a + 1, c = a + n + 1, d = c + 1;
                mesh.triangles.push_back({a, c, b});
                mesh.triangles.push_back({b, c, d});
            }
        }
        scene::SceneObject object;
        object.name = "terrain";
        object.shapes.push_back(scene::Shape{mesh, scene::Pose{}});
        return object;
    }

    double residentMegabytes()
    {
        std::ifstream statm("/proc/self/statm");
        long pages = 0, resident = 0;
        statm >> pages >> resident;
        return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
    }

    void BM_Build100kTriangleScene(benchmark::State &state)
    {
        const scene::SceneObject object = terrain();
        double rssDelta = 0.0;
        for (auto _ : state)
        {
            const double before = residentMegabytes();
            const auto geometry = scene::FclGeometry::build(scene::Scene::create({object}));
            rssDelta = residentMegabytes() - before;
            benchmark::DoNotOptimize(geometry.get());
        }
        state.counters["triangles"] =
            static_cast<double>(std::get<scene::Mesh>(object.shapes[0].geometry).triangles.size());
        state.counters["rss_delta_MB"] = rssDelta;
    }
    BENCHMARK(BM_Build100kTriangleScene)->Unit(benchmark::kMillisecond)->Iterations(5);

    void BM_Hash100kTriangleScene(benchmark::State &state)
    {
        const std::vector<scene::SceneObject> objects = {terrain()};
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(scene::Scene::create(objects)->hash());
        }
    }
    BENCHMARK(BM_Hash100kTriangleScene)->Unit(benchmark::kMillisecond)->Iterations(5);

    void BM_ArmAgainst100kTriangles(benchmark::State &state)
    {
        robot::ChainOptions options;
        options.allowedCollisions = robot::builtinArmAllowedCollisions();
        options.base.translation().z() = 0.05;
        robot::ChainCollisionChecker checker(robot::KinematicChain::fromUrdf(robot::builtinArmUrdf(), options),
                                             scene::FclGeometry::build(scene::Scene::create({terrain()})), false);
        std::mt19937 rng(1);
        std::vector<std::vector<double>> qs(1024, std::vector<double>(7));
        const auto &chain = *checker.chain();
        for (auto &q : qs)
        {
            for (std::size_t j = 0; j < 7; ++j)
            {
                q[j] = std::uniform_real_distribution<double>(chain.lowerBounds()[j], chain.upperBounds()[j])(rng);
            }
        }
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(checker.isCollisionFree(qs[i].data()));
            i = (i + 1) % qs.size();
        }
        state.SetItemsProcessed(state.iterations());
    }
    BENCHMARK(BM_ArmAgainst100kTriangles);
}  // namespace
