#include "gitstar/planner/scene/PaddedMesh.h"

#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace gitstar
{
    namespace scene
    {
        namespace
        {
            /** Triangles over merged vertices: STL and inline meshes repeat a corner once per triangle, and a
                vertex normal needs every face around the corner. */
            Mesh welded(const Mesh &mesh)
            {
                Mesh result;
                std::map<std::array<double, 3>, int> index;
                std::vector<int> remap(mesh.vertices.size());
                for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
                {
                    const Eigen::Vector3d &v = mesh.vertices[i];
                    const auto inserted = index.emplace(std::array<double, 3>{v.x(), v.y(), v.z()},
                                                        static_cast<int>(result.vertices.size()));
                    if (inserted.second)
                    {
                        result.vertices.push_back(v);
                    }
                    remap[i] = inserted.first->second;
                }
                for (const auto &triangle : mesh.triangles)
                {
                    std::array<int, 3> t{};
                    for (int k = 0; k < 3; ++k)
                    {
                        if (triangle[k] < 0 || static_cast<std::size_t>(triangle[k]) >= remap.size())
                        {
                            throw std::invalid_argument("mesh: triangle vertex index out of range");
                        }
                        t[k] = remap[static_cast<std::size_t>(triangle[k])];
                    }
                    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
                    {
                        result.triangles.push_back(t);
                    }
                }
                return result;
            }

            /** True if every directed edge appears once and its reverse once: a closed surface whose triangles
                are all wound the same way. */
            bool closedAndConsistentlyWound(const Mesh &mesh)
            {
                std::map<std::pair<int, int>, int> directed;
                for (const auto &t : mesh.triangles)
                {
                    for (int k = 0; k < 3; ++k)
                    {
                        if (++directed[{t[k], t[(k + 1) % 3]}] > 1)
                        {
                            return false;
                        }
                    }
                }
                for (const auto &edge : directed)
                {
                    if (directed.count({edge.first.second, edge.first.first}) == 0)
                    {
                        return false;
                    }
                }
                return !mesh.triangles.empty();
            }

            double angleAt(const Eigen::Vector3d &corner, const Eigen::Vector3d &a, const Eigen::Vector3d &b)
            {
                const Eigen::Vector3d u = a - corner, w = b - corner;
                return std::atan2(u.cross(w).norm(), u.dot(w));
            }
        }  // namespace

        Mesh paddedMesh(const Mesh &mesh, double padding)
        {
            if (!(padding >= 0.0) || !std::isfinite(padding))
            {
                throw std::invalid_argument("mesh padding must be a non-negative number");
            }
            if (padding == 0.0)
            {
                return mesh;
            }
            Mesh result = welded(mesh);
            const std::size_t n = result.vertices.size();
            if (result.triangles.empty())
            {
                return result;
            }

            // Raw face normals (length = twice the area), the surface centroid and the enclosed volume.
            std::vector<Eigen::Vector3d> faceNormals;
            faceNormals.reserve(result.triangles.size());
            Eigen::Vector3d weightedCentre = Eigen::Vector3d::Zero();
            double totalArea = 0.0, signedVolume = 0.0, extent = 0.0;
            for (const auto &v : result.vertices)
            {
                extent = std::max(extent, (v - result.vertices.front()).norm());
            }
            for (const auto &t : result.triangles)
            {
                const Eigen::Vector3d &a = result.vertices[t[0]], &b = result.vertices[t[1]],
                                      &c = result.vertices[t[2]];
                const Eigen::Vector3d normal = (b - a).cross(c - a);
                faceNormals.push_back(normal);
                const double area = 0.5 * normal.norm();
                weightedCentre += area * (a + b + c) / 3.0;
                totalArea += area;
                signedVolume += a.dot(b.cross(c)) / 6.0;
            }
            const Eigen::Vector3d centroid = totalArea > 0.0 ? Eigen::Vector3d(weightedCentre / totalArea)
                                                             : Eigen::Vector3d(result.vertices.front());
            // Slivers below this area carry no usable direction.
            const double minimumDoubleArea = 1e-12 * extent * extent;
            const bool useWinding =
                closedAndConsistentlyWound(result) && std::abs(signedVolume) > 1e-12 * extent * extent * extent;
            const double windingSign = signedVolume < 0.0 ? -1.0 : 1.0;

            std::vector<bool> usable(faceNormals.size());
            for (std::size_t f = 0; f < faceNormals.size(); ++f)
            {
                usable[f] = faceNormals[f].norm() > minimumDoubleArea;
                if (!usable[f])
                {
                    continue;
                }
                Eigen::Vector3d unit = faceNormals[f].normalized();
                if (useWinding)
                {
                    unit *= windingSign;
                }
                else
                {
                    const auto &t = result.triangles[f];
                    const Eigen::Vector3d centre =
                        (result.vertices[t[0]] + result.vertices[t[1]] + result.vertices[t[2]]) / 3.0;
                    if (unit.dot(centre - centroid) < 0.0)
                    {
                        unit = -unit;
                    }
                }
                faceNormals[f] = unit;
            }

            // Angle-weighted vertex normals: independent of how the faces around a corner are triangulated.
            std::vector<Eigen::Vector3d> vertexNormals(n, Eigen::Vector3d::Zero());
            std::vector<std::vector<std::size_t>> adjacent(n);
            for (std::size_t f = 0; f < result.triangles.size(); ++f)
            {
                if (!usable[f])
                {
                    continue;
                }
                const auto &t = result.triangles[f];
                for (int k = 0; k < 3; ++k)
                {
                    const int v = t[k];
                    const double angle =
                        angleAt(result.vertices[v], result.vertices[t[(k + 1) % 3]], result.vertices[t[(k + 2) % 3]]);
                    vertexNormals[v] += angle * faceNormals[f];
                    adjacent[v].push_back(f);
                }
            }

            std::vector<Eigen::Vector3d> moved = result.vertices;
            for (std::size_t v = 0; v < n; ++v)
            {
                Eigen::Vector3d direction = vertexNormals[v];
                if (!(direction.norm() > 1e-12))
                {
                    // Faces that cancel out (a knife edge) or no usable face: away from the centroid.
                    direction = result.vertices[v] - centroid;
                    if (!(direction.norm() > 1e-12 * std::max(extent, 1.0)))
                    {
                        continue;
                    }
                }
                direction.normalize();
                double smallestCosine = 1.0;
                for (const std::size_t f : adjacent[v])
                {
                    smallestCosine = std::min(smallestCosine, direction.dot(faceNormals[f]));
                }
                const double factor =
                    smallestCosine * kMaxVertexOffsetFactor > 1.0 ? 1.0 / smallestCosine : kMaxVertexOffsetFactor;
                moved[v] += padding * factor * direction;
            }
            result.vertices = std::move(moved);
            return result;
        }
    }  // namespace scene
}  // namespace gitstar
