// Forward kinematics against values computed by hand, URDF joint types, bounds and the reach bound.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "gitstar/planner/robot/BuiltinArm.h"
#include "gitstar/planner/robot/KinematicChain.h"

namespace
{
    using namespace gitstar::robot;

    std::string readFile(const std::string &path)
    {
        std::ifstream in(path);
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }

    struct Arm
    {
        KinematicChainPtr chain = KinematicChain::fromUrdf(builtinArmUrdf());
        std::vector<Eigen::Isometry3d> transforms = std::vector<Eigen::Isometry3d>(chain->links().size());

        Eigen::Isometry3d flange(const std::vector<double> &q)
        {
            chain->forwardKinematics(q.data(), transforms.data());
            return transforms[static_cast<std::size_t>(chain->linkIndex("panda_link8"))];
        }
    };

    TEST(BuiltinArmKinematics, ZeroConfiguration)
    {
        // All joints at 0: shoulder 0.333, upper arm 0.316 and forearm 0.384 stack to 1.033; the flange hangs
        // 0.107 below joint 7, whose axis points down; x collects +0.0825 - 0.0825 + 0.088.
        Arm arm;
        const Eigen::Isometry3d flange = arm.flange({0, 0, 0, 0, 0, 0, 0});
        EXPECT_TRUE(flange.translation().isApprox(Eigen::Vector3d(0.088, 0.0, 0.926), 1e-12));
        EXPECT_TRUE(flange.linear().col(2).isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
    }

    TEST(BuiltinArmKinematics, BaseRotation)
    {
        Arm arm;
        const Eigen::Isometry3d flange = arm.flange({M_PI / 2, 0, 0, 0, 0, 0, 0});
        EXPECT_TRUE(flange.translation().isApprox(Eigen::Vector3d(0.0, 0.088, 0.926), 1e-12));
    }

    TEST(BuiltinArmKinematics, ElbowBentNinetyDegrees)
    {
        // q4 = -pi/2 turns the forearm about the elbow axis (world -y) at (0.0825, 0, 0.649): joint 5 moves to
        // (0.0825 + 0.384, 0, 0.649 + 0.0825) and the wrist offset (0.088 down, 0.107 along the flange)
        // turns into (-0.107, 0, -0.088), giving the flange at (0.3595, 0, 0.6435), pointing along -x.
        Arm arm;
        const Eigen::Isometry3d flange = arm.flange({0, 0, 0, -M_PI / 2, 0, 0, 0});
        EXPECT_TRUE(flange.translation().isApprox(Eigen::Vector3d(0.3595, 0.0, 0.6435), 1e-12))
            << flange.translation().transpose();
        EXPECT_TRUE(flange.linear().col(2).isApprox(Eigen::Vector3d(-1, 0, 0), 1e-12));
    }

    TEST(BuiltinArmKinematics, BoundsAreThePandaJointLimits)
    {
        Arm arm;
        ASSERT_EQ(arm.chain->variableCount(), 7u);
        const std::vector<double> lower = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
        const std::vector<double> upper = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
        EXPECT_EQ(arm.chain->lowerBounds(), lower);
        EXPECT_EQ(arm.chain->upperBounds(), upper);
        EXPECT_EQ(arm.chain->variableNames().front(), "panda_joint1");
    }

    TEST(BuiltinArmKinematics, BasePoseMovesEverything)
    {
        ChainOptions options;
        options.base.translation() = Eigen::Vector3d(1, 2, 3);
        const auto chain = KinematicChain::fromUrdf(builtinArmUrdf(), options);
        std::vector<Eigen::Isometry3d> transforms(chain->links().size());
        const std::vector<double> q(7, 0.0);
        chain->forwardKinematics(q.data(), transforms.data());
        EXPECT_TRUE(transforms[static_cast<std::size_t>(chain->linkIndex("panda_link8"))].translation().isApprox(
            Eigen::Vector3d(1.088, 2.0, 3.926), 1e-12));
    }

    TEST(BuiltinArmKinematics, DisplacementBoundHoldsForRandomMotions)
    {
        // The reach-based bound must never be below the true motion of any link origin.
        Arm arm;
        std::srand(11);
        auto uniform = [](double lo, double hi) { return lo + (hi - lo) * std::rand() / RAND_MAX; };
        std::vector<Eigen::Isometry3d> before(arm.transforms.size()), after(arm.transforms.size());
        for (int trial = 0; trial < 500; ++trial)
        {
            std::vector<double> a(7), b(7);
            for (std::size_t j = 0; j < 7; ++j)
            {
                a[j] = uniform(arm.chain->lowerBounds()[j], arm.chain->upperBounds()[j]);
                b[j] =
                    std::clamp(a[j] + uniform(-0.05, 0.05), arm.chain->lowerBounds()[j], arm.chain->upperBounds()[j]);
            }
            arm.chain->forwardKinematics(a.data(), before.data());
            arm.chain->forwardKinematics(b.data(), after.data());
            const double bound = arm.chain->displacementBound(a.data(), b.data());
            for (std::size_t l = 0; l < before.size(); ++l)
            {
                ASSERT_LE((after[l].translation() - before[l].translation()).norm(), bound + 1e-12);
            }
        }
    }

    TEST(TreeRobotKinematics, EveryJointTypeAndABranch)
    {
        const auto chain =
            KinematicChain::fromUrdf(readFile(std::string(GITSTAR_TEST_DATA_DIR) + "/scene/tree_robot.urdf"));
        ASSERT_EQ(chain->variableCount(), 4u);
        EXPECT_EQ(chain->variableNames(), (std::vector<std::string>{"lift", "turn", "left", "right"}));
        EXPECT_DOUBLE_EQ(chain->lowerBounds()[0], 0.0);
        EXPECT_DOUBLE_EQ(chain->upperBounds()[0], 0.5);
        EXPECT_DOUBLE_EQ(chain->lowerBounds()[1], -M_PI);  // continuous
        EXPECT_DOUBLE_EQ(chain->upperBounds()[1], M_PI);
        std::vector<Eigen::Isometry3d> t(chain->links().size());
        const std::vector<double> q = {0.2, M_PI / 2, 0.3, -0.4};
        chain->forwardKinematics(q.data(), t.data());
        auto at = [&](const char *name) { return t[static_cast<std::size_t>(chain->linkIndex(name))]; };
        // Lift 0.1 + 0.2, turntable 0.6 higher, palm 0.3 out along the turned x axis (now +y).
        EXPECT_TRUE(at("mast").translation().isApprox(Eigen::Vector3d(0, 0, 0.3), 1e-12));
        EXPECT_TRUE(at("palm").translation().isApprox(Eigen::Vector3d(0, 0.3, 0.9), 1e-12));
        // Fingers sit 0.05 either side of the palm along its y axis (now -x), turned by their own joints.
        EXPECT_TRUE(at("finger_left").translation().isApprox(Eigen::Vector3d(-0.05, 0.3, 0.9), 1e-12));
        EXPECT_TRUE(at("finger_right").translation().isApprox(Eigen::Vector3d(0.05, 0.3, 0.9), 1e-12));
        EXPECT_NEAR(Eigen::AngleAxisd(at("finger_left").linear()).angle(), M_PI / 2 + 0.3, 1e-12);
        EXPECT_NEAR(Eigen::AngleAxisd(at("finger_right").linear()).angle(), M_PI / 2 - 0.4, 1e-12);
        // The capsule convention: the mast's cylinder is named capsule_*.
        EXPECT_TRUE(std::holds_alternative<gitstar::scene::Capsule>(chain->shapes()[1].geometry));
    }

    TEST(KinematicChainErrors, RejectsBadUrdf)
    {
        EXPECT_THROW(KinematicChain::fromUrdf("<robot"), std::invalid_argument);
        const std::string floating = R"(<robot name="r"><link name="a"/><link name="b"/>
            <joint name="j" type="floating"><parent link="a"/><child link="b"/></joint></robot>)";
        EXPECT_THROW(KinematicChain::fromUrdf(floating), std::invalid_argument);
        ChainOptions options;
        options.allowedCollisions = {{"panda_link1", "no_such_link"}};
        try
        {
            KinematicChain::fromUrdf(builtinArmUrdf(), options);
            FAIL() << "expected an error";
        }
        catch (const std::invalid_argument &error)
        {
            EXPECT_NE(std::string(error.what()).find("no_such_link"), std::string::npos);
        }
    }
}  // namespace
