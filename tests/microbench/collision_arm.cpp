// State validity checks per second for the built-in 7-DoF arm: in shelf_insertion, in a random 50-object
// scene, and broken down into forward kinematics, self-collision only and the OMPL validity checker.
#include <benchmark/benchmark.h>

#include <random>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "gitstar/planner/robot/BuiltinArm.h"
#include "gitstar/planner/robot/ChainCollisionChecker.h"
#include "gitstar/planner/scene/SceneProblem.h"

namespace
{
    using namespace gitstar;

    robot::KinematicChainPtr arm()
    {
        robot::ChainOptions options;
        options.allowedCollisions = robot::builtinArmAllowedCollisions();
        return robot::KinematicChain::fromUrdf(robot::builtinArmUrdf(), options);
    }

    /** Uniform joint samples, as a sampling-based planner would check them. */
    std::vector<std::vector<double>> samples(const robot::KinematicChain &chain, std::size_t count)
    {
        std::mt19937 rng(42);
        std::vector<std::vector<double>> result(count, std::vector<double>(chain.variableCount()));
        for (auto &q : result)
        {
            for (std::size_t j = 0; j < q.size(); ++j)
            {
                q[j] = std::uniform_real_distribution<double>(chain.lowerBounds()[j], chain.upperBounds()[j])(rng);
            }
        }
        return result;
    }

    /** 50 random primitives (boxes, spheres, capsules, cylinders) of 3-15 cm in a 1.6 m cube around the arm,
        keeping the base column clear. */
    scene::ScenePtr randomScene(unsigned int seed)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> position(-0.8, 0.8), height(0.0, 1.2), size(0.03, 0.15);
        std::vector<scene::SceneObject> objects;
        while (objects.size() < 50)
        {
            scene::SceneObject object;
            object.name = "obstacle_" + std::to_string(objects.size());
            object.pose.position = Eigen::Vector3d(position(rng), position(rng), height(rng));
            if (object.pose.position.head<2>().norm() < 0.25)
            {
                continue;
            }
            object.pose.orientation = Eigen::Quaterniond::UnitRandom();
            scene::Shape shape;
            switch (objects.size() % 4)
            {
                case 0:
                    shape.geometry = scene::Box{Eigen::Vector3d(size(rng), size(rng), size(rng))};
                    break;
                case 1:
                    shape.geometry = scene::Sphere{size(rng)};
                    break;
                case 2:
                    shape.geometry = scene::Capsule{0.5 * size(rng), size(rng)};
                    break;
                default:
                    shape.geometry = scene::Cylinder{0.5 * size(rng), size(rng)};
            }
            object.shapes.push_back(shape);
            objects.push_back(std::move(object));
        }
        return scene::Scene::create(std::move(objects));
    }

    void runChecks(benchmark::State &state, robot::ChainCollisionChecker &checker,
                   const std::vector<std::vector<double>> &qs)
    {
        std::size_t i = 0, valid = 0;
        for (auto _ : state)
        {
            valid += checker.isCollisionFree(qs[i].data()) ? 1 : 0;
            i = (i + 1) % qs.size();
        }
        state.SetItemsProcessed(state.iterations());
        state.counters["valid_fraction"] = static_cast<double>(valid) / static_cast<double>(state.iterations());
    }

    void BM_ForwardKinematics(benchmark::State &state)
    {
        const auto chain = arm();
        const auto qs = samples(*chain, 1024);
        std::vector<Eigen::Isometry3d> transforms(chain->links().size());
        std::size_t i = 0;
        for (auto _ : state)
        {
            chain->forwardKinematics(qs[i].data(), transforms.data());
            benchmark::DoNotOptimize(transforms.data());
            i = (i + 1) % qs.size();
        }
        state.SetItemsProcessed(state.iterations());
    }
    BENCHMARK(BM_ForwardKinematics);

    void BM_SelfCollisionOnly(benchmark::State &state)
    {
        robot::ChainCollisionChecker checker(arm(), scene::FclGeometry::build(scene::Scene::create({})));
        runChecks(state, checker, samples(*checker.chain(), 1024));
    }
    BENCHMARK(BM_SelfCollisionOnly);

    void BM_ShelfInsertion(benchmark::State &state)
    {
        const auto problem =
            std::dynamic_pointer_cast<const scene::SceneProblem>(scene::makeSceneProblem("shelf_insertion"));
        robot::ChainCollisionChecker checker(arm(), problem->geometry(), state.range(0) != 0);
        runChecks(state, checker, samples(*checker.chain(), 1024));
    }
    BENCHMARK(BM_ShelfInsertion)->ArgName("self")->Arg(1)->Arg(0);

    void BM_Random50(benchmark::State &state)
    {
        robot::ChainCollisionChecker checker(arm(), scene::FclGeometry::build(randomScene(7)), state.range(0) != 0);
        runChecks(state, checker, samples(*checker.chain(), 1024));
    }
    BENCHMARK(BM_Random50)->ArgName("self")->Arg(1)->Arg(0);

    /** The planner-facing path: OMPL SpaceInformation::isValid (bounds check plus the checker). */
    void BM_OmplIsValidShelfInsertion(benchmark::State &state)
    {
        const auto problem = scene::makeSceneProblem("shelf_insertion");
        const auto setup = problem->makeSetup();
        const auto si = setup->getSpaceInformation();
        std::vector<ompl::base::State *> states(1024);
        si->allocStateSampler()->sampleUniform(states[0] = si->allocState());
        auto sampler = si->allocStateSampler();
        for (auto &s : states)
        {
            if (s == nullptr)
            {
                s = si->allocState();
            }
            sampler->sampleUniform(s);
        }
        std::size_t i = 0;
        for (auto _ : state)
        {
            benchmark::DoNotOptimize(si->isValid(states[i]));
            i = (i + 1) % states.size();
        }
        state.SetItemsProcessed(state.iterations());
        for (auto *s : states)
        {
            si->freeState(s);
        }
    }
    BENCHMARK(BM_OmplIsValidShelfInsertion);
}  // namespace
