#include "gitstar/planner/robot/CartesianPath.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

namespace gitstar
{
    namespace robot
    {
        namespace
        {
            /** Small enough not to bend the solution near a well-conditioned pose, large enough to keep the
                update bounded next to a singularity. */
            constexpr double kDamping = 1e-3;
            constexpr int kMaxIterations = 100;
            /** A step of ikStep metres that needs more joint motion than this has jumped to another branch or
                passed through a singularity. */
            constexpr double kMaxJointChangePerMetre = 100.0;

            std::string at(double travelled)
            {
                std::ostringstream out;
                out.precision(3);
                out << travelled * 1000.0 << " mm along the line";
                return out.str();
            }

            /** The links whose joints move `link`, each with its variable. */
            std::vector<std::size_t> movingAncestors(const KinematicChain &chain, std::size_t link)
            {
                std::vector<std::size_t> ancestors;
                for (int current = static_cast<int>(link); current >= 0; current = chain.links()[current].parent)
                {
                    if (chain.links()[current].variable >= 0)
                    {
                        ancestors.push_back(static_cast<std::size_t>(current));
                    }
                }
                return ancestors;
            }

            /** Position and orientation error that takes `current` to `target`, both in the world frame. */
            Eigen::Matrix<double, 6, 1> poseError(const Eigen::Isometry3d &target, const Eigen::Isometry3d &current)
            {
                Eigen::Matrix<double, 6, 1> error;
                error.head<3>() = target.translation() - current.translation();
                const Eigen::AngleAxisd rotation(target.linear() * current.linear().transpose());
                error.tail<3>() = rotation.angle() * rotation.axis();
                return error;
            }
        }  // namespace

        std::vector<std::vector<double>> followStraightLine(const KinematicChain &chain,
                                                            const std::vector<double> &from, std::size_t link,
                                                            const Eigen::Vector3d &displacement,
                                                            const StraightLineOptions &options)
        {
            const std::size_t n = chain.variableCount();
            if (from.size() != n)
            {
                throw std::invalid_argument("the chain has " + std::to_string(n) + " joints, the configuration " +
                                            std::to_string(from.size()) + " values");
            }
            if (link >= chain.links().size())
            {
                throw std::invalid_argument("no link with index " + std::to_string(link));
            }
            const double length = displacement.norm();
            if (!(length > 0.0) || !std::isfinite(length) || !(options.ikStep > 0.0) ||
                !(options.waypointSpacing >= options.ikStep))
            {
                throw std::invalid_argument("the line needs a finite, non-zero length and ikStep <= waypointSpacing");
            }
            const std::vector<std::size_t> ancestors = movingAncestors(chain, link);
            if (ancestors.empty())
            {
                throw std::invalid_argument("link '" + chain.links()[link].name + "' is not moved by any joint");
            }

            std::vector<Eigen::Isometry3d> frames(chain.links().size());
            Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(from.data(), static_cast<Eigen::Index>(n));
            chain.forwardKinematics(q.data(), frames.data());
            const Eigen::Isometry3d start = frames[link];

            const auto steps = static_cast<std::size_t>(std::ceil(length / options.ikStep));
            const auto stepsPerWaypoint = std::max<std::size_t>(
                1u, static_cast<std::size_t>(std::floor(options.waypointSpacing / options.ikStep)));
            std::vector<std::vector<double>> waypoints{from};
            Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(6, static_cast<Eigen::Index>(n));
            for (std::size_t step = 1; step <= steps; ++step)
            {
                const double fraction = static_cast<double>(step) / static_cast<double>(steps);
                Eigen::Isometry3d target = start;
                target.translation() += fraction * displacement;
                const Eigen::VectorXd previous = q;

                bool converged = false;
                for (int iteration = 0; iteration < kMaxIterations; ++iteration)
                {
                    chain.forwardKinematics(q.data(), frames.data());
                    const Eigen::Matrix<double, 6, 1> error = poseError(target, frames[link]);
                    if (error.head<3>().norm() <= options.tolerance && error.tail<3>().norm() <= options.tolerance)
                    {
                        converged = true;
                        break;
                    }
                    jacobian.setZero();
                    const Eigen::Vector3d point = frames[link].translation();
                    for (const std::size_t ancestor : ancestors)
                    {
                        const KinematicChain::Link &moving = chain.links()[ancestor];
                        const Eigen::Vector3d axis = frames[ancestor].linear() * moving.axis;
                        const auto column = static_cast<Eigen::Index>(moving.variable);
                        if (moving.joint == KinematicChain::JointType::Prismatic)
                        {
                            jacobian.col(column).head<3>() = axis;
                        }
                        else
                        {
                            jacobian.col(column).head<3>() = axis.cross(point - frames[ancestor].translation());
                            jacobian.col(column).tail<3>() = axis;
                        }
                    }
                    const Eigen::Matrix<double, 6, 6> damped =
                        jacobian * jacobian.transpose() + kDamping * kDamping * Eigen::Matrix<double, 6, 6>::Identity();
                    q += jacobian.transpose() * damped.ldlt().solve(error);
                }
                const double travelled = fraction * length;
                if (!converged)
                {
                    throw std::invalid_argument("the chain cannot keep link '" + chain.links()[link].name +
                                                "' on the line (near a singularity) " + at(travelled));
                }
                for (std::size_t i = 0; i < n; ++i)
                {
                    const auto index = static_cast<Eigen::Index>(i);
                    if (q[index] < chain.lowerBounds()[i] || q[index] > chain.upperBounds()[i])
                    {
                        throw std::invalid_argument("joint '" + chain.variableNames()[i] + "' leaves its limits " +
                                                    at(travelled));
                    }
                }
                if ((q - previous).lpNorm<Eigen::Infinity>() > kMaxJointChangePerMetre * length / steps)
                {
                    throw std::invalid_argument("the joint solution jumps " + at(travelled));
                }
                if (step % stepsPerWaypoint == 0u || step == steps)
                {
                    waypoints.emplace_back(q.data(), q.data() + n);
                }
            }
            return waypoints;
        }
    }  // namespace robot
}  // namespace gitstar
