#include "gitstar/planner/scene/MeshFiles.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <stdexcept>

#include <octomap/OcTree.h>

namespace gitstar
{
    namespace scene
    {
        namespace
        {
            void collectTriangles(const aiScene &scene, const aiNode &node, const aiMatrix4x4 &parentTransform,
                                  const Eigen::Vector3d &scale, Mesh &out)
            {
                const aiMatrix4x4 transform = parentTransform * node.mTransformation;
                for (unsigned int m = 0; m < node.mNumMeshes; ++m)
                {
                    const aiMesh &mesh = *scene.mMeshes[node.mMeshes[m]];
                    const int base = static_cast<int>(out.vertices.size());
                    for (unsigned int v = 0; v < mesh.mNumVertices; ++v)
                    {
                        const aiVector3D p = transform * mesh.mVertices[v];
                        out.vertices.emplace_back(scale.x() * p.x, scale.y() * p.y, scale.z() * p.z);
                    }
                    for (unsigned int f = 0; f < mesh.mNumFaces; ++f)
                    {
                        const aiFace &face = mesh.mFaces[f];
                        if (face.mNumIndices == 3)
                        {
                            out.triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                                                     base + static_cast<int>(face.mIndices[1]),
                                                     base + static_cast<int>(face.mIndices[2])});
                        }
                    }
                }
                for (unsigned int c = 0; c < node.mNumChildren; ++c)
                {
                    collectTriangles(scene, *node.mChildren[c], transform, scale, out);
                }
            }
        }  // namespace

        Mesh loadMeshFile(const std::string &path, const Eigen::Vector3d &scale)
        {
            std::error_code error;
            if (!std::filesystem::is_regular_file(path, error))
            {
                throw std::runtime_error("mesh file '" + path + "' not found");
            }
            Assimp::Importer importer;
            const aiScene *scene = importer.ReadFile(
                path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
            if (scene == nullptr || scene->mRootNode == nullptr)
            {
                throw std::runtime_error("mesh file '" + path + "' could not be read: " + importer.GetErrorString());
            }
            Mesh mesh;
            collectTriangles(*scene, *scene->mRootNode, aiMatrix4x4(), scale, mesh);
            if (mesh.triangles.empty())
            {
                throw std::runtime_error("mesh file '" + path + "' has no triangles");
            }
            return mesh;
        }

        Octree loadOctreeFile(const std::string &path)
        {
            std::error_code error;
            if (!std::filesystem::is_regular_file(path, error))
            {
                throw std::runtime_error("octree file '" + path + "' not found");
            }
            octomap::OcTree tree(0.1);
            if (!tree.readBinary(path))
            {
                throw std::runtime_error("octree file '" + path + "' is not a readable OctoMap .bt file");
            }
            // Expanding pruned nodes turns every leaf into a finest-resolution voxel.
            tree.expand();
            Octree octree;
            octree.resolution = tree.getResolution();
            for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
            {
                if (tree.isNodeOccupied(*it))
                {
                    const octomap::point3d c = it.getCoordinate();
                    octree.occupiedCentres.emplace_back(c.x(), c.y(), c.z());
                }
            }
            if (octree.occupiedCentres.empty())
            {
                throw std::runtime_error("octree file '" + path + "' has no occupied voxels");
            }
            return octree;
        }

        Octree octreeFromPoints(const std::vector<Eigen::Vector3d> &points, double resolution)
        {
            octomap::OcTree tree(resolution);
            for (const auto &p : points)
            {
                tree.updateNode(
                    octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())),
                    true);
            }
            tree.expand();
            Octree octree;
            octree.resolution = resolution;
            for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
            {
                if (tree.isNodeOccupied(*it))
                {
                    const octomap::point3d c = it.getCoordinate();
                    octree.occupiedCentres.emplace_back(c.x(), c.y(), c.z());
                }
            }
            return octree;
        }
    }  // namespace scene
}  // namespace gitstar
