#pragma once

#include <ompl/base/StateValidityChecker.h>

#include "gitstar/planner/robot/RobotModel.h"
#include "gitstar/planner/scene/CollisionWorld.h"

namespace gitstar
{
    namespace robot
    {
        /** A free-flying rigid body made of one or more shapes, in SE(2) (moving in the plane z = height,
            rotating about z) or SE(3). State values in scene files: x y yaw, or x y z qw qx qy qz. */
        class RigidBodyRobot : public RobotModel
        {
        public:
            /** Throws std::invalid_argument for an empty shape list or an unknown space. */
            RigidBodyRobot(const scene::RobotSpec &spec, scene::FclGeometryPtr geometry);

            std::string description() const override;
            unsigned int valueCount() const override;
            ompl::base::SpaceInformationPtr makeSpaceInformation(double resolution) const override;
            void toState(const std::vector<double> &values, const ompl::base::SpaceInformation &si,
                         ompl::base::State *state) const override;

            /** Body-to-world transform of a state of this robot's space. */
            Eigen::Isometry3d bodyPose(const ompl::base::State *state) const;

            bool isPlanar() const { return planar_; }

        private:
            friend class RigidBodyValidityChecker;

            bool planar_;
            Eigen::Vector3d lower_, upper_;
            double height_;
            std::vector<scene::Shape> shapes_;
            std::vector<std::shared_ptr<const scene::FclShape>> fclShapes_;
            /** Largest distance from the body origin to any point of its shapes. */
            double radius_{0.0};
            scene::FclGeometryPtr geometry_;
        };

        /** Validity checker for a RigidBodyRobot; owns its shape poses and world, one thread at a time. */
        class RigidBodyValidityChecker : public ompl::base::StateValidityChecker
        {
        public:
            RigidBodyValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                     std::shared_ptr<const RigidBodyRobot> robot);

            bool isValid(const ompl::base::State *state) const override;

            double clearance(const ompl::base::State *state) const override;

        private:
            void place(const ompl::base::State *state) const;

            std::shared_ptr<const RigidBodyRobot> robot_;
            mutable scene::CollisionWorld world_;
            mutable std::vector<Eigen::Isometry3d> poses_;
            mutable std::vector<Eigen::AlignedBox3d> boxes_;
        };
    }  // namespace robot
}  // namespace gitstar
