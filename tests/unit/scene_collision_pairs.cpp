// Collision answers against hand-computed cases for every shape pair class: for each pair we place the query
// so that it penetrates by 1e-3, touches exactly, or is separated by a small gap, along an axis where the
// contact distance is known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "gitstar/planner/scene/CollisionWorld.h"
#include "gitstar/planner/scene/MeshFiles.h"
#include "gitstar/planner/scene/SegmentDistance.h"

namespace
{
    using namespace gitstar::scene;

    /** An obstacle at the origin and a query shape whose centre sits at x = contact + offset, where contact is
        the centre distance at which the two just touch. */
    struct PairCase
    {
        std::string name;
        ShapeGeometry obstacle;
        ShapeGeometry query;
        double contact;
        /** Smallest gap that FCL resolves for this pair: 1e-6 where FCL decides analytically or with
            triangle tests, larger where it runs GJK with its default tolerance. */
        double resolvedGap;
    };

    Mesh unitCubeMesh()
    {
        Mesh mesh;
        for (int i = 0; i < 8; ++i)
        {
            mesh.vertices.emplace_back((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
        }
        mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                          {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
        return mesh;
    }

    bool collidesAt(const PairCase &pair, double x)
    {
        SceneObject object;
        object.name = "obstacle";
        object.shapes.push_back(Shape{pair.obstacle, Pose{}});
        const auto geometry = FclGeometry::build(Scene::create({object}));
        CollisionWorld world(geometry);
        const FclShape query(pair.query);
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = Eigen::Vector3d(x, 0.0, 0.0);
        return world.collides(*query.geometry(), pose, query.worldBox(pose));
    }

    std::vector<PairCase> cases()
    {
        return {
            {"box_box", Box{Eigen::Vector3d(1, 1, 1)}, Box{Eigen::Vector3d(0.4, 0.4, 0.4)}, 0.7, 1e-6},
            {"sphere_sphere", Sphere{0.5}, Sphere{0.25}, 0.75, 1e-6},
            {"box_sphere", Box{Eigen::Vector3d(1, 1, 1)}, Sphere{0.25}, 0.75, 1e-6},
            {"sphere_capsule", Sphere{0.5}, Capsule{0.1, 0.6}, 0.6, 1e-6},
            {"capsule_capsule", Capsule{0.2, 1.0}, Capsule{0.1, 0.6}, 0.3, 1e-6},
            {"box_capsule", Box{Eigen::Vector3d(1, 1, 1)}, Capsule{0.1, 0.6}, 0.6, 1e-6},
            {"box_cylinder", Box{Eigen::Vector3d(1, 1, 1)}, Cylinder{0.1, 0.6}, 0.6, 1e-6},
            {"cylinder_sphere", Cylinder{0.3, 1.0}, Sphere{0.2}, 0.5, 1e-6},
            {"box_cone", Box{Eigen::Vector3d(1, 1, 1)}, Cone{0.2, 0.5}, 0.7, 1e-6},
            {"halfspace_sphere", Halfspace{Eigen::Vector3d::UnitX(), 0.0}, Sphere{0.25}, 0.25, 1e-6},
            {"halfspace_box", Halfspace{Eigen::Vector3d::UnitX(), 0.0}, Box{Eigen::Vector3d(0.4, 0.4, 0.4)}, 0.2, 1e-6},
            {"plane_capsule", Plane{Eigen::Vector3d::UnitX(), 0.0}, Capsule{0.1, 0.6}, 0.1, 1e-6},
            {"mesh_box", unitCubeMesh(), Box{Eigen::Vector3d(0.4, 0.4, 0.4)}, 0.7, 1e-6},
            {"mesh_sphere", unitCubeMesh(), Sphere{0.25}, 0.75, 1e-6},
            {"octree_box", octreeFromPoints({Eigen::Vector3d(0.05, 0.05, 0.05)}, 0.1),
             Box{Eigen::Vector3d(0.2, 0.2, 0.2)}, 0.2, 1e-6},
            {"octree_sphere", octreeFromPoints({Eigen::Vector3d(0.05, 0.05, 0.05)}, 0.1), Sphere{0.1}, 0.2, 1e-6},
        };
    }

    class ShapePairs : public ::testing::TestWithParam<PairCase>
    {
    };

    TEST_P(ShapePairs, PenetratingCollides)
    {
        EXPECT_TRUE(collidesAt(GetParam(), GetParam().contact - 1e-3));
    }

    TEST_P(ShapePairs, SeparatedByTheResolvedGapIsFree)
    {
        EXPECT_FALSE(collidesAt(GetParam(), GetParam().contact + GetParam().resolvedGap));
    }

    TEST_P(ShapePairs, ClearlySeparatedIsFree)
    {
        EXPECT_FALSE(collidesAt(GetParam(), GetParam().contact + 1e-2));
    }

    INSTANTIATE_TEST_SUITE_P(Fcl, ShapePairs, ::testing::ValuesIn(cases()),
                             [](const ::testing::TestParamInfo<PairCase> &info) { return info.param.name; });

    TEST(ShapePairsTouching, ExactContactCountsAsCollisionExceptForGjkPairs)
    {
        // Exact touching is a measure-zero case that planners never rely on; we pin FCL 0.7's answers so that
        // a change shows up here. Pairs decided analytically or by triangle tests report touching as a
        // collision; box-capsule, box-cone (GJK) and octree-sphere report it as free.
        const std::set<std::string> touchingIsFree = {"box_capsule", "box_cone", "octree_sphere"};
        for (const auto &pair : cases())
        {
            EXPECT_EQ(collidesAt(pair, pair.contact), touchingIsFree.count(pair.name) == 0) << pair.name;
        }
    }

    TEST(SegmentDistance, MatchesHandComputedCases)
    {
        using V = Eigen::Vector3d;
        // Parallel segments 1 apart.
        EXPECT_NEAR(segmentDistanceSquared(V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), V(1, 1, 0)), 1.0, 1e-12);
        // Crossing segments.
        EXPECT_NEAR(segmentDistanceSquared(V(-1, 0, 0), V(1, 0, 0), V(0, -1, 0.5), V(0, 1, 0.5)), 0.25, 1e-12);
        // End point to interior.
        EXPECT_NEAR(segmentDistanceSquared(V(0, 0, 0), V(0, 0, 1), V(2, 0, 0.5), V(3, 0, 0.5)), 4.0, 1e-12);
        // Degenerate (points).
        EXPECT_NEAR(segmentDistanceSquared(V(0, 0, 0), V(0, 0, 0), V(0, 3, 4), V(0, 3, 4)), 25.0, 1e-12);
        // Skew segments whose closest points are both end points.
        EXPECT_NEAR(segmentDistanceSquared(V(0, 0, 0), V(1, 0, 0), V(2, 1, 0), V(3, 1, 5)), 2.0, 1e-12);
    }

    TEST(SegmentDistance, CapsuleTestAgreesWithFcl)
    {
        // Random capsule pairs: our analytic test and FCL must agree except within 1e-6 of contact.
        std::srand(3);
        auto uniform = [] { return 2.0 * std::rand() / RAND_MAX - 1.0; };
        const FclShape a(Capsule{0.1, 0.5}), b(Capsule{0.15, 0.3});
        const auto request = booleanCollisionRequest();
        fcl::CollisionResultd result;
        int disagreements = 0, collisions = 0;
        for (int i = 0; i < 2000; ++i)
        {
            Eigen::Isometry3d pa = Eigen::Isometry3d::Identity(), pb = Eigen::Isometry3d::Identity();
            pa.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
            pb.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
            pb.translation() = 0.6 * Eigen::Vector3d(uniform(), uniform(), uniform());
            const bool fclHit = fclCollide(*a.geometry(), pa, *b.geometry(), pb, request, result);
            const Eigen::Vector3d za = pa.linear().col(2) * 0.25, zb = pb.linear().col(2) * 0.15;
            const double d = std::sqrt(segmentDistanceSquared(pa.translation() - za, pa.translation() + za,
                                                              pb.translation() - zb, pb.translation() + zb));
            const bool ours = d <= 0.25;
            collisions += ours ? 1 : 0;
            if (ours != fclHit && std::abs(d - 0.25) > 1e-6)
            {
                ++disagreements;
            }
        }
        EXPECT_EQ(disagreements, 0);
        EXPECT_GT(collisions, 100);
        EXPECT_LT(collisions, 1900);
    }
}  // namespace
