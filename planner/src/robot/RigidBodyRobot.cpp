#include "gitstar/planner/robot/RigidBodyRobot.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "gitstar/planner/robot/StepMotionValidator.h"

namespace gitstar
{
    namespace robot
    {
        RigidBodyRobot::RigidBodyRobot(const scene::RobotSpec &spec, scene::FclGeometryPtr geometry)
            : planar_(spec.space == "se2"),
              lower_(spec.lower),
              upper_(spec.upper),
              height_(spec.height),
              shapes_(spec.shapes),
              geometry_(std::move(geometry))
        {
            if (spec.space != "se2" && spec.space != "se3")
            {
                throw std::invalid_argument("rigid body: space must be se2 or se3");
            }
            if (shapes_.empty())
            {
                throw std::invalid_argument("rigid body: needs at least one shape");
            }
            for (const auto &shape : shapes_)
            {
                fclShapes_.push_back(std::make_shared<const scene::FclShape>(shape.geometry));
                radius_ = std::max(radius_, shape.pose.position.norm() + scene::boundingRadius(shape.geometry));
            }
            if (!std::isfinite(radius_))
            {
                throw std::invalid_argument("rigid body: shapes must be bounded (no planes or half spaces)");
            }
        }

        std::string RigidBodyRobot::description() const
        {
            return std::string("rigid body in ") + (planar_ ? "SE(2)" : "SE(3)") + " with " +
                   std::to_string(shapes_.size()) + " shapes";
        }

        unsigned int RigidBodyRobot::valueCount() const
        {
            return planar_ ? 3u : 7u;
        }

        Eigen::Isometry3d RigidBodyRobot::bodyPose(const ompl::base::State *state) const
        {
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            if (planar_)
            {
                const auto *s = state->as<ompl::base::SE2StateSpace::StateType>();
                pose.translation() = Eigen::Vector3d(s->getX(), s->getY(), height_);
                pose.linear() = Eigen::AngleAxisd(s->getYaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
            }
            else
            {
                const auto *s = state->as<ompl::base::SE3StateSpace::StateType>();
                const auto &r = s->rotation();
                pose.translation() = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
                pose.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
            }
            return pose;
        }

        ompl::base::SpaceInformationPtr RigidBodyRobot::makeSpaceInformation(double resolution) const
        {
            const int used = planar_ ? 2 : 3;
            ompl::base::RealVectorBounds bounds(static_cast<unsigned int>(used));
            for (int i = 0; i < used; ++i)
            {
                bounds.setLow(static_cast<unsigned int>(i), lower_[i]);
                bounds.setHigh(static_cast<unsigned int>(i), upper_[i]);
            }
            ompl::base::StateSpacePtr space;
            if (planar_)
            {
                auto se2 = std::make_shared<ompl::base::SE2StateSpace>();
                se2->setBounds(bounds);
                space = se2;
            }
            else
            {
                auto se3 = std::make_shared<ompl::base::SE3StateSpace>();
                se3->setBounds(bounds);
                space = se3;
            }
            auto si = std::make_shared<ompl::base::SpaceInformation>(space);
            auto self = std::static_pointer_cast<const RigidBodyRobot>(shared_from_this());
            si->setStateValidityChecker(std::make_shared<RigidBodyValidityChecker>(si, self));
            const double radius = radius_;
            si->setMotionValidator(std::make_shared<StepMotionValidator>(
                si,
                [self, radius](const ompl::base::State *a, const ompl::base::State *b)
                {
                    const Eigen::Isometry3d pa = self->bodyPose(a), pb = self->bodyPose(b);
                    // Interpolation moves the origin along a line and turns by at most the relative angle.
                    const double angle = Eigen::AngleAxisd(pa.linear().transpose() * pb.linear()).angle();
                    return (pb.translation() - pa.translation()).norm() + radius * angle;
                },
                resolution));
            si->setup();
            return si;
        }

        void RigidBodyRobot::toState(const std::vector<double> &values, const ompl::base::SpaceInformation &,
                                     ompl::base::State *state) const
        {
            if (values.size() != valueCount())
            {
                throw std::invalid_argument(std::string("rigid body state: expected ") +
                                            (planar_ ? "3 values (x y yaw)" : "7 values (x y z qw qx qy qz)") +
                                            ", got " + std::to_string(values.size()));
            }
            if (planar_)
            {
                auto *s = state->as<ompl::base::SE2StateSpace::StateType>();
                s->setXY(values[0], values[1]);
                s->setYaw(values[2]);
                return;
            }
            const Eigen::Quaterniond q(values[3], values[4], values[5], values[6]);
            if (std::abs(q.norm() - 1.0) > 1e-6)
            {
                throw std::invalid_argument("rigid body state: the quaternion must have unit norm");
            }
            auto *s = state->as<ompl::base::SE3StateSpace::StateType>();
            s->setXYZ(values[0], values[1], values[2]);
            s->rotation().w = q.w();
            s->rotation().x = q.x();
            s->rotation().y = q.y();
            s->rotation().z = q.z();
        }

        RigidBodyValidityChecker::RigidBodyValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                           std::shared_ptr<const RigidBodyRobot> robot)
            : ompl::base::StateValidityChecker(si),
              robot_(std::move(robot)),
              world_(robot_->geometry_),
              boxes_(robot_->fclShapes_.size())
        {
            poses_.resize(robot_->fclShapes_.size(), Eigen::Isometry3d::Identity());
            specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
        }

        void RigidBodyValidityChecker::place(const ompl::base::State *state) const
        {
            const Eigen::Isometry3d body = robot_->bodyPose(state);
            for (std::size_t i = 0; i < poses_.size(); ++i)
            {
                poses_[i] = body * robot_->shapes_[i].pose.toIsometry();
                boxes_[i] = robot_->fclShapes_[i]->worldBox(poses_[i]);
            }
        }

        bool RigidBodyValidityChecker::isValid(const ompl::base::State *state) const
        {
            if (!si_->satisfiesBounds(state))
            {
                return false;
            }
            place(state);
            for (std::size_t i = 0; i < poses_.size(); ++i)
            {
                if (world_.collides(*robot_->fclShapes_[i]->geometry(), poses_[i], boxes_[i]))
                {
                    return false;
                }
            }
            return true;
        }

        double RigidBodyValidityChecker::clearance(const ompl::base::State *state) const
        {
            place(state);
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < poses_.size(); ++i)
            {
                best = std::min(best, world_.distance(*robot_->fclShapes_[i]->geometry(), poses_[i]));
            }
            return best;
        }
    }  // namespace robot
}  // namespace gitstar
