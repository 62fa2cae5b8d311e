// The scene id is a SHA-256 over a canonical form: equal geometry gives an equal id whatever the order of
// objects, shapes or octree voxels, and whatever the sign of a quaternion; any geometric change changes it.
#include <gtest/gtest.h>

#include <algorithm>

#include "gitstar/planner/scene/SceneHash.h"

namespace
{
    using namespace gitstar::scene;

    std::vector<SceneObject> objects()
    {
        SceneObject table{"table", Pose{}, {}};
        table.pose.position = Eigen::Vector3d(0.5, 0.0, 0.2);
        table.shapes.push_back(Shape{Box{Eigen::Vector3d(1.0, 0.6, 0.04)}, Pose{}});
        Pose leg;
        leg.position = Eigen::Vector3d(0.4, 0.25, -0.35);
        table.shapes.push_back(Shape{Cylinder{0.02, 0.7}, leg});
        SceneObject cup{"cup", Pose{}, {Shape{Sphere{0.04}, Pose{}}}};
        cup.pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
        SceneObject cloud{"cloud", Pose{}, {}};
        Octree octree;
        octree.resolution = 0.05;
        octree.occupiedCentres = {Eigen::Vector3d(0.025, 0.025, 0.025), Eigen::Vector3d(0.075, 0.025, 0.025)};
        cloud.shapes.push_back(Shape{octree, Pose{}});
        return {table, cup, cloud};
    }

    TEST(SceneHash, KnownDigest)
    {
        EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
        EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    }

    TEST(SceneHash, IndependentOfObjectShapeAndVoxelOrder)
    {
        auto a = objects();
        auto b = objects();
        std::reverse(b.begin(), b.end());
        std::reverse(b.back().shapes.begin(), b.back().shapes.end());  // table's shapes
        auto &voxels = std::get<Octree>(b.front().shapes[0].geometry).occupiedCentres;
        std::reverse(voxels.begin(), voxels.end());
        EXPECT_EQ(Scene::create(a)->hash(), Scene::create(b)->hash());
        EXPECT_EQ(canonicalSerialisation(a), canonicalSerialisation(b));
    }

    TEST(SceneHash, QuaternionSignAndNegativeZeroDoNotMatter)
    {
        auto a = objects();
        auto b = objects();
        b[1].pose.orientation.coeffs() = -b[1].pose.orientation.coeffs();
        b[1].pose.position.x() = -0.0;
        EXPECT_EQ(Scene::create(a)->hash(), Scene::create(b)->hash());
    }

    TEST(SceneHash, AnyGeometricChangeChangesTheHash)
    {
        const std::string reference = Scene::create(objects())->hash();
        auto moved = objects();
        moved[0].pose.position.z() += 1e-9;
        auto resized = objects();
        std::get<Sphere>(resized[1].shapes[0].geometry).radius = 0.0400001;
        auto renamed = objects();
        renamed[1].name = "mug";
        auto retyped = objects();
        retyped[1].shapes[0].geometry = Capsule{0.04, 0.0};
        for (const auto &changed : {moved, resized, renamed, retyped})
        {
            EXPECT_NE(Scene::create(changed)->hash(), reference);
        }
        EXPECT_EQ(reference.size(), 64u);
    }

    TEST(Scene, ObjectsAreSortedAndNamesUnique)
    {
        const auto scene = Scene::create(objects());
        ASSERT_EQ(scene->objects().size(), 3u);
        EXPECT_EQ(scene->objects()[0].name, "cloud");
        EXPECT_EQ(scene->objects()[2].name, "table");
        EXPECT_EQ(scene->shapeCount(), 4u);
        auto twice = objects();
        twice.push_back(twice[0]);
        EXPECT_THROW(Scene::create(twice), std::invalid_argument);
    }
}  // namespace
