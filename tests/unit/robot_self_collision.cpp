// Self-collision on and off, the allowed-collision matrix (adjacent links by default, plus user pairs), link
// padding, and collision reports naming what was hit.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "gitstar/planner/robot/BuiltinArm.h"
#include "gitstar/planner/robot/ChainCollisionChecker.h"

namespace
{
    using namespace gitstar;
    using robot::ChainCollisionChecker;
    using robot::ChainOptions;
    using robot::KinematicChain;

    std::string treeUrdf()
    {
        std::ifstream in(std::string(GITSTAR_TEST_DATA_DIR) + "/scene/tree_robot.urdf");
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }

    scene::FclGeometryPtr emptyScene()
    {
        return scene::FclGeometry::build(scene::Scene::create({}));
    }

    TEST(SelfCollision, CrossedFingersCollideUnlessAllowedOrDisabled)
    {
        // The fingers start 0.1 apart, pointing along x; turning them towards each other crosses them.
        const std::vector<double> open = {0.0, 0.0, 0.0, 0.0};
        const std::vector<double> crossed = {0.0, 0.0, -0.6, 0.6};
        ChainCollisionChecker checker(KinematicChain::fromUrdf(treeUrdf()), emptyScene());
        EXPECT_TRUE(checker.isCollisionFree(open.data()));
        const auto report = checker.report(crossed.data());
        EXPECT_TRUE(report.collides);
        EXPECT_TRUE(report.selfCollision);
        EXPECT_EQ(report.link + "/" + report.other, "finger_left/finger_right");

        checker.setSelfCollision(false);
        EXPECT_TRUE(checker.isCollisionFree(crossed.data()));

        ChainOptions options;
        options.allowedCollisions = {{"finger_right", "finger_left"}};
        ChainCollisionChecker allowed(KinematicChain::fromUrdf(treeUrdf(), options), emptyScene());
        EXPECT_TRUE(allowed.isCollisionFree(crossed.data()));
    }

    TEST(SelfCollision, AdjacentAndFixedJointedLinksAreAllowed)
    {
        const auto chain = KinematicChain::fromUrdf(treeUrdf());
        auto index = [&](const char *name) { return static_cast<std::size_t>(chain->linkIndex(name)); };
        EXPECT_TRUE(chain->isAllowed(index("base"), index("mast")));
        EXPECT_TRUE(chain->isAllowed(index("turntable"), index("palm")));  // fixed joint: one rigid body
        // Fingers hang off the palm, which is fixed to the turntable: both count as adjacent.
        EXPECT_TRUE(chain->isAllowed(index("finger_left"), index("turntable")));
        EXPECT_FALSE(chain->isAllowed(index("finger_left"), index("finger_right")));
        EXPECT_FALSE(chain->isAllowed(index("base"), index("turntable")));
    }

    TEST(SelfCollision, BuiltinArmFoldedOntoItselfCollides)
    {
        robot::ChainOptions options;
        options.allowedCollisions = robot::builtinArmAllowedCollisions();
        ChainCollisionChecker checker(KinematicChain::fromUrdf(robot::builtinArmUrdf(), options), emptyScene());
        const std::vector<double> ready = {0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4};
        EXPECT_TRUE(checker.isCollisionFree(ready.data())) << checker.report(ready.data()).other;
        // Shoulder pitched fully back with the elbow folded: the hand comes down onto the base.
        std::mt19937 rng(5);
        int selfHits = 0;
        const auto chain = checker.chain();
        for (int i = 0; i < 300; ++i)
        {
            std::vector<double> q(7);
            for (std::size_t j = 0; j < 7; ++j)
            {
                q[j] = std::uniform_real_distribution<double>(chain->lowerBounds()[j], chain->upperBounds()[j])(rng);
            }
            const auto report = checker.report(q.data());
            if (report.collides)
            {
                EXPECT_TRUE(report.selfCollision);
                EXPECT_FALSE(chain->isAllowed(static_cast<std::size_t>(chain->linkIndex(report.link)),
                                              static_cast<std::size_t>(chain->linkIndex(report.other))));
                ++selfHits;
            }
        }
        // About a fifth of uniform samples fold the arm into itself.
        EXPECT_GT(selfHits, 20);
        EXPECT_LT(selfHits, 150);
    }

    TEST(Padding, GrowsPrimitiveLinksByThePadding)
    {
        // A wall 5 mm from the base box's +x face (the box is 0.4 wide, centred at the origin).
        scene::SceneObject wall;
        wall.name = "wall";
        wall.pose.position = Eigen::Vector3d(0.2 + 0.005 + 0.05, 0, 0.05);
        wall.shapes.push_back(scene::Shape{scene::Box{Eigen::Vector3d(0.1, 1, 0.1)}, scene::Pose{}});
        const auto geometry = scene::FclGeometry::build(scene::Scene::create({wall}));
        const std::vector<double> q = {0.0, 0.0, 0.0, 0.0};
        for (double padding : {0.0, 0.004, 0.006})
        {
            ChainOptions options;
            options.padding = padding;
            ChainCollisionChecker checker(KinematicChain::fromUrdf(treeUrdf(), options), geometry);
            const auto report = checker.report(q.data());
            EXPECT_EQ(report.collides, padding > 0.005) << padding;
            if (report.collides)
            {
                EXPECT_EQ(report.link, "base");
                EXPECT_EQ(report.other, "wall");
                EXPECT_FALSE(report.selfCollision);
            }
            else
            {
                EXPECT_NEAR(checker.clearance(q.data()), 0.005 - padding, 1e-6);
            }
        }
    }
}  // namespace
