// Padding of meshes and octrees: a padded unit cube collides with spheres within the padding of a face and of a
// vertex and not beyond it; convex meshes enclose every point within the padding (winding-number test); the
// winding, welding and open-mesh fallbacks; padding 0 is the identity; octree dilation; hashes and link padding.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <unistd.h>

#include "gitstar/planner/robot/ChainCollisionChecker.h"
#include "gitstar/planner/scene/CollisionWorld.h"
#include "gitstar/planner/scene/MeshFiles.h"
#include "gitstar/planner/scene/PaddedMesh.h"
#include "gitstar/planner/scene/PaddedOctree.h"

namespace
{
    using namespace gitstar;
    using namespace gitstar::scene;

    constexpr double kPadding = 0.05;
    constexpr double kProbeRadius = 0.1;

    const int kCubeTriangles[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                       {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};

    Eigen::Vector3d cubeCorner(int i)
    {
        return Eigen::Vector3d((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    }

    /** The unit cube centred on the origin, wound counter-clockwise seen from outside. */
    Mesh unitCube()
    {
        Mesh mesh;
        for (int i = 0; i < 8; ++i)
        {
            mesh.vertices.push_back(cubeCorner(i));
        }
        for (const auto &t : kCubeTriangles)
        {
            mesh.triangles.push_back({t[0], t[1], t[2]});
        }
        return mesh;
    }

    /** The same cube as a soup, three fresh vertices per triangle, as an STL without vertex joining gives. */
    Mesh unitCubeSoup()
    {
        Mesh mesh;
        for (const auto &t : kCubeTriangles)
        {
            const int first = static_cast<int>(mesh.vertices.size());
            for (int k = 0; k < 3; ++k)
            {
                mesh.vertices.push_back(cubeCorner(t[k]));
            }
            mesh.triangles.push_back({first, first + 1, first + 2});
        }
        return mesh;
    }

    Mesh reversed(Mesh mesh)
    {
        for (auto &t : mesh.triangles)
        {
            std::swap(t[1], t[2]);
        }
        return mesh;
    }

    bool collidesWithSphereAt(const ShapeGeometry &obstacle, const Eigen::Vector3d &centre, double radius)
    {
        SceneObject object;
        object.name = "obstacle";
        object.shapes.push_back(Shape{obstacle, Pose{}});
        CollisionWorld world(FclGeometry::build(Scene::create({object})));
        const FclShape probe(Sphere{radius});
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = centre;
        return world.collides(*probe.geometry(), pose, probe.worldBox(pose));
    }

    /** Centre of a probe sphere whose surface is gap from the cube's +x face. */
    Eigen::Vector3d offFace(double gap)
    {
        return Eigen::Vector3d(0.5 + gap + kProbeRadius, 0.1, -0.2);
    }

    /** Centre of a probe sphere whose surface is gap from the cube's (+,+,+) corner, along the diagonal. */
    Eigen::Vector3d offCorner(double gap)
    {
        return Eigen::Vector3d::Constant(0.5) + (gap + kProbeRadius) * Eigen::Vector3d::Ones().normalized();
    }

    void expectPaddedCubeBehaviour(const Mesh &cube, const std::string &label)
    {
        const ShapeGeometry padded = scene::padded(cube, kPadding);
        EXPECT_FALSE(collidesWithSphereAt(cube, offFace(0.5 * kPadding), kProbeRadius)) << label;
        EXPECT_TRUE(collidesWithSphereAt(padded, offFace(0.5 * kPadding), kProbeRadius)) << label;
        EXPECT_FALSE(collidesWithSphereAt(padded, offFace(1.5 * kPadding), kProbeRadius)) << label;
        EXPECT_FALSE(collidesWithSphereAt(cube, offCorner(0.5 * kPadding), kProbeRadius)) << label;
        EXPECT_TRUE(collidesWithSphereAt(padded, offCorner(0.5 * kPadding), kProbeRadius)) << label;
    }

    TEST(MeshPadding, PaddedCubeCollidesWithinThePaddingOfAFaceAndAVertexOnly)
    {
        expectPaddedCubeBehaviour(unitCube(), "indexed");
    }

    TEST(MeshPadding, SoupsAreWeldedAndInsideOutWindingIsTurnedRound)
    {
        expectPaddedCubeBehaviour(unitCubeSoup(), "soup");
        expectPaddedCubeBehaviour(reversed(unitCube()), "inside-out");
        const Mesh padded = paddedMesh(unitCubeSoup(), kPadding);
        EXPECT_EQ(padded.vertices.size(), 8u);
        EXPECT_EQ(padded.triangles.size(), 12u);
    }

    TEST(MeshPadding, ABoxMeshBecomesExactlyTheGrownBox)
    {
        for (const Mesh &cube : {unitCube(), reversed(unitCube())})
        {
            const Mesh padded = paddedMesh(cube, kPadding);
            ASSERT_EQ(padded.vertices.size(), 8u);
            for (const auto &v : padded.vertices)
            {
                EXPECT_TRUE(v.cwiseAbs().isApprox(Eigen::Vector3d::Constant(0.5 + kPadding), 1e-12)) << v.transpose();
            }
        }
    }

    TEST(MeshPadding, ZeroPaddingIsTheIdentity)
    {
        const Mesh soup = unitCubeSoup();
        const Mesh same = paddedMesh(soup, 0.0);
        EXPECT_EQ(same.vertices, soup.vertices);
        EXPECT_EQ(same.triangles, soup.triangles);
        const ShapeGeometry geometry = scene::padded(soup, 0.0);
        EXPECT_EQ(std::get<Mesh>(geometry).vertices, soup.vertices);
        const Octree octree = octreeFromPoints({Eigen::Vector3d(0.05, 0.05, 0.05)}, 0.1);
        EXPECT_EQ(std::get<Octree>(scene::padded(octree, 0.0)).occupiedCentres, octree.occupiedCentres);
        EXPECT_THROW(paddedMesh(soup, -0.01), std::invalid_argument);
    }

    /** Winding number of a closed mesh around p: 1 inside a counter-clockwise wound solid, 0 outside. */
    double windingNumber(const Mesh &mesh, const Eigen::Vector3d &p)
    {
        double solidAngle = 0.0;
        for (const auto &t : mesh.triangles)
        {
            const Eigen::Vector3d a = mesh.vertices[t[0]] - p, b = mesh.vertices[t[1]] - p, c = mesh.vertices[t[2]] - p;
            const double la = a.norm(), lb = b.norm(), lc = c.norm();
            solidAngle +=
                2.0 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
        }
        return solidAngle / (4.0 * M_PI);
    }

    Mesh tetrahedron()
    {
        Mesh mesh;
        mesh.vertices = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
        mesh.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
        for (auto &v : mesh.vertices)
        {
            v *= 0.3;
        }
        return mesh;
    }

    /** A regular 12-sided prism, radius 0.2 and height 0.1, with fan caps around centre vertices. */
    Mesh prism()
    {
        Mesh mesh;
        const int sides = 12;
        for (int i = 0; i < sides; ++i)
        {
            const double angle = 2.0 * M_PI * i / sides;
            mesh.vertices.emplace_back(0.2 * std::cos(angle), 0.2 * std::sin(angle), -0.05);
            mesh.vertices.emplace_back(0.2 * std::cos(angle), 0.2 * std::sin(angle), 0.05);
        }
        const int bottom = static_cast<int>(mesh.vertices.size());
        mesh.vertices.emplace_back(0, 0, -0.05);
        mesh.vertices.emplace_back(0, 0, 0.05);
        for (int i = 0; i < sides; ++i)
        {
            const int a = 2 * i, b = 2 * ((i + 1) % sides);
            mesh.triangles.push_back({a, b, b + 1});
            mesh.triangles.push_back({a, b + 1, a + 1});
            mesh.triangles.push_back({bottom, b, a});
            mesh.triangles.push_back({bottom + 1, a + 1, b + 1});
        }
        return mesh;
    }

    /** An L-shaped prism (non-convex): the unit square minus its (+x, +y) quarter, 0.4 thick. */
    Mesh lShape()
    {
        const std::vector<Eigen::Vector2d> outline = {{0, 0}, {1, 0}, {1, 0.5}, {0.5, 0.5}, {0.5, 1}, {0, 1}};
        Mesh mesh;
        for (const auto &p : outline)
        {
            mesh.vertices.emplace_back(p.x(), p.y(), -0.2);
            mesh.vertices.emplace_back(p.x(), p.y(), 0.2);
        }
        const int n = static_cast<int>(outline.size());
        for (int i = 0; i < n; ++i)
        {
            const int a = 2 * i, b = 2 * ((i + 1) % n);
            mesh.triangles.push_back({a, b, b + 1});
            mesh.triangles.push_back({a, b + 1, a + 1});
        }
        // Caps: the L split into the triangles (0,1,2), (0,2,3), (0,3,4), (0,4,5) of the outline, which all lie
        // inside it because the outline is star-shaped around vertex 0.
        for (int i = 1; i + 1 < n; ++i)
        {
            mesh.triangles.push_back({0, 2 * (i + 1), 2 * i});
            mesh.triangles.push_back({1, 2 * i + 1, 2 * (i + 1) + 1});
        }
        return mesh;
    }

    /** Samples points within padding of the solid (a surface point plus an outward step shorter than
        padding, in any direction on the outer side of its face) and counts those the padded mesh misses. */
    int pointsMissed(const Mesh &mesh, double padding, int samples)
    {
        const Mesh padded = paddedMesh(mesh, padding);
        std::mt19937 random(7);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::normal_distribution<double> gaussian;
        int missed = 0;
        for (int s = 0; s < samples; ++s)
        {
            const auto &t = mesh.triangles[random() % mesh.triangles.size()];
            double u = unit(random), v = unit(random);
            if (u + v > 1.0)
            {
                u = 1.0 - u;
                v = 1.0 - v;
            }
            const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
            // Surface points near edges and corners matter most; push a third of them onto an edge.
            if (s % 3 == 0)
            {
                v = 0.0;
            }
            const Eigen::Vector3d surface = a + u * (b - a) + v * (c - a);
            const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
            Eigen::Vector3d direction(gaussian(random), gaussian(random), gaussian(random));
            direction.normalize();
            if (direction.dot(normal) < 0.0)
            {
                direction = -direction;
            }
            const Eigen::Vector3d point = surface + 0.999 * padding * unit(random) * direction;
            if (std::abs(windingNumber(padded, point) - 1.0) > 1e-6)
            {
                ++missed;
            }
        }
        return missed;
    }

    TEST(MeshPadding, ConvexMeshesEncloseEveryPointWithinThePadding)
    {
        EXPECT_EQ(pointsMissed(unitCube(), kPadding, 3000), 0);
        EXPECT_EQ(pointsMissed(tetrahedron(), kPadding, 3000), 0);
        EXPECT_EQ(pointsMissed(prism(), 0.02, 3000), 0);
    }

    TEST(MeshPadding, NonConvexLShapeEnclosesThePaddingWhenThinnerThanItsWalls)
    {
        const Mesh shape = lShape();
        ASSERT_NEAR(windingNumber(shape, Eigen::Vector3d(0.25, 0.25, 0)), 1.0, 1e-9);
        ASSERT_NEAR(windingNumber(shape, Eigen::Vector3d(0.75, 0.75, 0)), 0.0, 1e-9);
        EXPECT_EQ(pointsMissed(shape, kPadding, 3000), 0);
        // The concave corner's vertical edge moves into the notch by the mitre of the two walls.
        const Mesh padded = paddedMesh(shape, kPadding);
        EXPECT_GE(padded.vertices[6].x(), 0.5 + kPadding - 1e-12);
        EXPECT_GE(padded.vertices[6].y(), 0.5 + kPadding - 1e-12);
    }

    TEST(MeshPadding, OpenMeshesMoveAwayFromTheCentroid)
    {
        // The cube without its +z face: not closed, so faces are oriented away from the surface centroid.
        Mesh open = unitCube();
        open.triangles.erase(open.triangles.begin() + 2, open.triangles.begin() + 4);
        const ShapeGeometry padded = scene::padded(open, kPadding);
        EXPECT_FALSE(collidesWithSphereAt(open, offFace(0.5 * kPadding), kProbeRadius));
        EXPECT_TRUE(collidesWithSphereAt(padded, offFace(0.5 * kPadding), kProbeRadius));
        EXPECT_FALSE(collidesWithSphereAt(padded, offFace(1.5 * kPadding), kProbeRadius));
        // A single triangle grows along its normal.
        Mesh triangle;
        triangle.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
        triangle.triangles = {{0, 1, 2}};
        const Mesh moved = paddedMesh(triangle, kPadding);
        for (const auto &v : moved.vertices)
        {
            EXPECT_NEAR(std::abs(v.z()), kPadding, 1e-12);
        }
    }

    TEST(MeshPadding, SharpVerticesAreCapped)
    {
        // A needle: a very flat tetrahedron-like spike whose tip would move far more than 10 paddings.
        Mesh needle;
        needle.vertices = {{0, 0, 10}, {0.1, 0, 0}, {-0.05, 0.0866, 0}, {-0.05, -0.0866, 0}};
        needle.triangles = {{0, 2, 1}, {0, 3, 2}, {0, 1, 3}, {1, 2, 3}};
        const Mesh padded = paddedMesh(needle, kPadding);
        EXPECT_LE((padded.vertices[0] - needle.vertices[0]).norm(), kMaxVertexOffsetFactor * kPadding + 1e-12);
        EXPECT_GT(padded.vertices[0].z(), needle.vertices[0].z());
    }

    TEST(OctreePadding, DilatesByWholeVoxelsThatMeetThePadding)
    {
        const Octree voxel = octreeFromPoints({Eigen::Vector3d(0.05, 0.05, 0.05)}, 0.1);
        ASSERT_EQ(voxel.occupiedCentres.size(), 1u);
        EXPECT_EQ(paddedOctree(voxel, 0.05).occupiedCentres.size(), 27u);
        // Two voxels out along one or two axes is 0.1 or 0.141 away, within 0.15; along three it is 0.173.
        EXPECT_EQ(paddedOctree(voxel, 0.15).occupiedCentres.size(), 125u - 8u);

        // The voxel spans [0, 0.1]^3; a probe 0.025 from its +x face hits only the padded octree.
        const double probe = 0.05;
        const Eigen::Vector3d nearFace(0.1 + 0.025 + probe, 0.05, 0.05);
        EXPECT_FALSE(collidesWithSphereAt(voxel, nearFace, probe));
        EXPECT_TRUE(collidesWithSphereAt(scene::padded(voxel, 0.05), nearFace, probe));
        // Dilation rounds up to whole voxels, so the padded octree reaches 0.1 beyond the face, not further.
        EXPECT_FALSE(
            collidesWithSphereAt(scene::padded(voxel, 0.05), Eigen::Vector3d(0.2 + 0.01 + probe, 0.05, 0.05), probe));
        EXPECT_THROW(paddedOctree(voxel, 100.0), std::invalid_argument);
        EXPECT_THROW(paddedOctree(voxel, -1.0), std::invalid_argument);
    }

    TEST(PaddingHash, PaddedGeometryHashesDifferently)
    {
        auto hashOf = [](const ShapeGeometry &geometry)
        {
            SceneObject object;
            object.name = "thing";
            object.shapes.push_back(Shape{geometry, Pose{}});
            return Scene::create({object})->hash();
        };
        EXPECT_NE(hashOf(unitCube()), hashOf(scene::padded(unitCube(), kPadding)));
        EXPECT_EQ(hashOf(unitCube()), hashOf(scene::padded(unitCube(), 0.0)));
        const Octree voxel = octreeFromPoints({Eigen::Vector3d(0.05, 0.05, 0.05)}, 0.1);
        EXPECT_NE(hashOf(voxel), hashOf(scene::padded(voxel, 0.05)));
    }

    TEST(LinkPadding, MeshLinksArePadded)
    {
        // A URDF link whose collision is the unit cube as an STL file, against a sphere half the padding away.
        namespace fs = std::filesystem;
        const fs::path directory =
            fs::path(testing::TempDir()) / ("gitstar_mesh_padding_" + std::to_string(::getpid()));
        fs::create_directories(directory);
        {
            std::ofstream stl(directory / "cube.stl");
            stl << "solid cube\n";
            for (const auto &t : kCubeTriangles)
            {
                stl << "facet normal 0 0 0\n outer loop\n";
                for (int k = 0; k < 3; ++k)
                {
                    const Eigen::Vector3d v = cubeCorner(t[k]);
                    stl << "  vertex " << v.x() << " " << v.y() << " " << v.z() << "\n";
                }
                stl << " endloop\nendfacet\n";
            }
            stl << "endsolid cube\n";
        }
        const std::string urdf = R"(<robot name="slider">
  <link name="base"/>
  <joint name="slide" type="prismatic">
    <parent link="base"/><child link="cube"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="cube"><collision><geometry><mesh filename="cube.stl"/></geometry></collision></link>
</robot>
)";
        SceneObject ball;
        ball.name = "ball";
        ball.pose.position = offFace(0.5 * kPadding);
        ball.shapes.push_back(Shape{Sphere{kProbeRadius}, Pose{}});
        const auto geometry = FclGeometry::build(Scene::create({ball}));
        const double q = 0.0;
        for (const double padding : {0.0, kPadding})
        {
            robot::ChainOptions options;
            options.meshDirectory = directory.string();
            options.padding = padding;
            robot::ChainCollisionChecker checker(robot::KinematicChain::fromUrdf(urdf, options), geometry);
            EXPECT_EQ(checker.isCollisionFree(&q), padding == 0.0) << padding;
        }
        fs::remove_all(directory);
    }
}  // namespace
