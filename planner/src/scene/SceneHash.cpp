#include "gitstar/planner/scene/SceneHash.h"

#include <openssl/evp.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace gitstar
{
    namespace scene
    {
        namespace
        {
            void writeNumber(std::string &out, double value)
            {
                if (value == 0.0)
                {
                    value = 0.0;  // folds -0 into +0
                }
                char buffer[40];
                std::snprintf(buffer, sizeof(buffer), "%.17g", value);
                out += buffer;
                out += ' ';
            }

            void writeVector(std::string &out, const Eigen::Vector3d &v)
            {
                writeNumber(out, v.x());
                writeNumber(out, v.y());
                writeNumber(out, v.z());
            }

            void writePose(std::string &out, const Pose &pose)
            {
                writeVector(out, pose.position);
                Eigen::Quaterniond q = pose.orientation;
                // q and -q are one rotation: pick the representative with the first non-zero of (w,x,y,z) > 0.
                const double components[4] = {q.w(), q.x(), q.y(), q.z()};
                for (double c : components)
                {
                    if (c != 0.0)
                    {
                        if (c < 0.0)
                        {
                            q.coeffs() = -q.coeffs();
                        }
                        break;
                    }
                }
                writeNumber(out, q.w());
                writeNumber(out, q.x());
                writeNumber(out, q.y());
                writeNumber(out, q.z());
            }

            struct GeometryWriter
            {
                std::string &out;
                void operator()(const Box &b) const { writeVector(out, b.size); }
                void operator()(const Sphere &s) const { writeNumber(out, s.radius); }
                void operator()(const Cylinder &c) const
                {
                    writeNumber(out, c.radius);
                    writeNumber(out, c.length);
                }
                void operator()(const Capsule &c) const
                {
                    writeNumber(out, c.radius);
                    writeNumber(out, c.length);
                }
                void operator()(const Cone &c) const
                {
                    writeNumber(out, c.radius);
                    writeNumber(out, c.length);
                }
                void operator()(const Plane &p) const
                {
                    writeVector(out, p.normal);
                    writeNumber(out, p.offset);
                }
                void operator()(const Halfspace &h) const
                {
                    writeVector(out, h.normal);
                    writeNumber(out, h.offset);
                }
                void operator()(const Mesh &m) const
                {
                    out += "v " + std::to_string(m.vertices.size()) + ' ';
                    for (const auto &v : m.vertices)
                    {
                        writeVector(out, v);
                    }
                    out += "t " + std::to_string(m.triangles.size()) + ' ';
                    for (const auto &t : m.triangles)
                    {
                        out += std::to_string(t[0]) + ' ' + std::to_string(t[1]) + ' ' + std::to_string(t[2]) + ' ';
                    }
                }
                void operator()(const Octree &o) const
                {
                    writeNumber(out, o.resolution);
                    // Voxel order carries no meaning, so sort the centres.
                    std::vector<Eigen::Vector3d> centres = o.occupiedCentres;
                    std::sort(centres.begin(), centres.end(),
                              [](const Eigen::Vector3d &a, const Eigen::Vector3d &b)
                              { return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3); });
                    out += "n " + std::to_string(centres.size()) + ' ';
                    for (const auto &c : centres)
                    {
                        writeVector(out, c);
                    }
                }
            };

            std::string serialiseShape(const Shape &shape)
            {
                std::string out = shapeTypeName(shape.geometry) + ' ';
                writePose(out, shape.pose);
                std::visit(GeometryWriter{out}, shape.geometry);
                return out;
            }

            struct DigestContextDeleter
            {
                void operator()(EVP_MD_CTX *context) const { EVP_MD_CTX_free(context); }
            };
        }  // namespace

        std::string canonicalSerialisation(const std::vector<SceneObject> &objects)
        {
            std::vector<const SceneObject *> sorted;
            for (const auto &object : objects)
            {
                sorted.push_back(&object);
            }
            std::sort(sorted.begin(), sorted.end(),
                      [](const SceneObject *a, const SceneObject *b) { return a->name < b->name; });
            std::string out = "gitstar-scene-v1\n";
            for (const SceneObject *object : sorted)
            {
                out += "object " + std::to_string(object->name.size()) + ':' + object->name + ' ';
                writePose(out, object->pose);
                std::vector<std::string> shapes;
                for (const auto &shape : object->shapes)
                {
                    shapes.push_back(serialiseShape(shape));
                }
                std::sort(shapes.begin(), shapes.end());
                out += '\n';
                for (const auto &shape : shapes)
                {
                    out += "  " + shape + '\n';
                }
            }
            return out;
        }

        std::string sha256Hex(const std::string &data)
        {
            std::unique_ptr<EVP_MD_CTX, DigestContextDeleter> context(EVP_MD_CTX_new());
            unsigned char digest[EVP_MAX_MD_SIZE];
            unsigned int length = 0;
            if (!context || EVP_DigestInit_ex(context.get(), EVP_sha256(), nullptr) != 1 ||
                EVP_DigestUpdate(context.get(), data.data(), data.size()) != 1 ||
                EVP_DigestFinal_ex(context.get(), digest, &length) != 1)
            {
                throw std::runtime_error("sha256: OpenSSL digest failed");
            }
            static const char hexDigits[] = "0123456789abcdef";
            std::string hex;
            hex.reserve(2 * length);
            for (unsigned int i = 0; i < length; ++i)
            {
                hex += hexDigits[digest[i] >> 4];
                hex += hexDigits[digest[i] & 0xF];
            }
            return hex;
        }
    }  // namespace scene
}  // namespace gitstar
