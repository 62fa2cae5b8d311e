#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "gitstar/planner/scene/FclShape.h"
#include "gitstar/planner/scene/Shape.h"

namespace gitstar
{
    namespace robot
    {
        /** How a URDF becomes a KinematicChain. */
        struct ChainOptions
        {
            /** Pose of the root link in the world. */
            Eigen::Isometry3d base{Eigen::Isometry3d::Identity()};
            /** Metres added around every collision shape (scene::padded: exact for primitives, a vertex offset
                for meshes). */
            double padding{0.0};
            /** Link-name pairs never checked against each other, on top of adjacent links. */
            std::vector<std::pair<std::string, std::string>> allowedCollisions;
            /** Directory that relative mesh file names are resolved against. */
            std::string meshDirectory{"."};
            /** Directories searched in order for package://<package>/<path> mesh names (robot::PackageResolver):
                each is a package itself, holds <package>/ or holds its package.xml further below. Empty:
                package:// meshes are an error. */
            std::vector<std::string> packagePath;
        };

        class KinematicChain;
        using KinematicChainPtr = std::shared_ptr<const KinematicChain>;

        /** A serial or tree robot parsed from URDF: links in parent-before-child order, one variable per
            revolute, continuous or prismatic joint, and the links' collision shapes as shared FCL geometry.
            Immutable, so one chain serves every worker; per-check buffers live in ChainCollisionChecker. */
        class KinematicChain
        {
        public:
            enum class JointType
            {
                Fixed,
                Revolute,
                Prismatic
            };

            struct Link
            {
                std::string name;
                /** Index of the parent link, -1 for the root. */
                int parent{-1};
                /** The joint from the parent: its type, origin in the parent frame and unit axis. */
                JointType joint{JointType::Fixed};
                std::string jointName;
                Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};
                Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};
                /** Index of the joint's variable, -1 for fixed joints. */
                int variable{-1};
            };

            /** One collision shape rigidly attached to a link. */
            struct LinkShape
            {
                std::size_t link;
                Eigen::Isometry3d origin;
                scene::ShapeGeometry geometry;
                std::shared_ptr<const scene::FclShape> fcl;
            };

            /** Parses the URDF. Throws std::invalid_argument naming the link or joint when the URDF is invalid
                or uses something unsupported (floating or planar joints, an unknown allowed-collision link). */
            static KinematicChainPtr fromUrdf(const std::string &urdfXml, const ChainOptions &options = {});

            std::size_t variableCount() const { return lower_.size(); }
            const std::vector<Link> &links() const { return links_; }
            const std::vector<LinkShape> &shapes() const { return shapes_; }
            /** Variable bounds; continuous joints get [-pi, pi]. */
            const std::vector<double> &lowerBounds() const { return lower_; }
            const std::vector<double> &upperBounds() const { return upper_; }
            const std::vector<std::string> &variableNames() const { return variableNames_; }
            /** Index of the link with this name, or -1. */
            int linkIndex(const std::string &name) const;

            /** Shape index pairs that self-collision checks, i.e. all pairs minus allowed link pairs. */
            const std::vector<std::pair<std::uint32_t, std::uint32_t>> &selfCheckPairs() const
            {
                return selfCheckPairs_;
            }

            /** True if collisions between links a and b are ignored (same rigid body, adjacent or allowed). */
            bool isAllowed(std::size_t a, std::size_t b) const;

            /** Link-to-world transforms for joint values q (variableCount() values) into linkToWorld, which must
                hold links().size() entries. Allocation-free. */
            void forwardKinematics(const double *q, Eigen::Isometry3d *linkToWorld) const;

            /** Upper bound on how far any point of the robot moves, in metres, when the joint values change
                linearly from a to b: the sum over variables of |b_i - a_i| times the variable's reach. */
            double displacementBound(const double *a, const double *b) const;

            /** Per-variable reach: the largest distance from the joint's axis to any shape it moves (1 for
                prismatic joints). */
            const std::vector<double> &reach() const { return reach_; }

        private:
            KinematicChain() = default;

            std::vector<Link> links_;
            std::vector<LinkShape> shapes_;
            std::vector<double> lower_, upper_, reach_;
            std::vector<std::string> variableNames_;
            /** Rigid-body group of each link: links joined by fixed joints share one. */
            std::vector<std::size_t> group_;
            /** allowed_[a * links + b]. */
            std::vector<bool> allowed_;
            std::vector<std::pair<std::uint32_t, std::uint32_t>> selfCheckPairs_;
        };
    }  // namespace robot
}  // namespace gitstar
