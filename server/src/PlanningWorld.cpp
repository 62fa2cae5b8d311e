#include "gitstar/server/PlanningWorld.h"

#include <sstream>

#include <fcl/geometry/shape/sphere.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "gitstar/planner/scene/SceneProblem.h"

namespace gitstar
{
    namespace server
    {
        namespace
        {
            std::vector<std::string> coordinateNames(const ompl::base::StateSpacePtr &space)
            {
                std::vector<std::string> names;
                const unsigned int n = space->getDimension();
                const auto *vector = dynamic_cast<const ompl::base::RealVectorStateSpace *>(space.get());
                for (unsigned int i = 0; i < n; ++i)
                {
                    std::string name = vector != nullptr ? vector->getDimensionName(i) : std::string();
                    names.push_back(name.empty() ? "q" + std::to_string(i) : name);
                }
                return names;
            }

            class ProblemWorld : public PlanningWorld
            {
            public:
                ProblemWorld(problems::ProblemPtr problem, std::string key)
                    : problem_(std::move(problem)), key_(std::move(key)), label_(problem_->label())
                {
                    jointNames_ = coordinateNames(problem_->makeSetup()->getStateSpace());
                }

                const std::string &key() const override { return key_; }
                const std::string &label() const override { return label_; }
                const std::vector<std::string> &jointNames() const override { return jointNames_; }
                ompl::geometric::SimpleSetupPtr makeSetup() const override { return problem_->makeSetup(); }
                bool hasDefaultQuery() const override { return true; }

                std::shared_ptr<const robot::ChainRobot> chainRobot() const override
                {
                    // The built-in arm scenes are scene problems with a chain; the hypercube problems have none.
                    const auto *sceneProblem = dynamic_cast<const scene::SceneProblem *>(problem_.get());
                    return sceneProblem != nullptr
                               ? std::dynamic_pointer_cast<const robot::ChainRobot>(sceneProblem->robot())
                               : nullptr;
                }

            private:
                problems::ProblemPtr problem_;
                std::string key_;
                std::string label_;
                std::vector<std::string> jointNames_;
            };

            /** A sphere at the first min(n, 3) coordinates against the scene. It owns its probe object, so each
                worker's checker is independent while the scene's geometry is shared. */
            class PointRobotValidityChecker : public ompl::base::StateValidityChecker
            {
            public:
                PointRobotValidityChecker(const ompl::base::SpaceInformationPtr &si, SceneGeometryPtr scene,
                                          double radius)
                    : StateValidityChecker(si),
                      scene_(std::move(scene)),
                      radius_(radius > 0.0 ? radius : 1e-6),
                      probe_(std::make_shared<fcl::Sphered>(radius_))
                {
                }

                bool isValid(const ompl::base::State *state) const override
                {
                    if (!si_->satisfiesBounds(state))
                    {
                        return false;
                    }
                    const auto *values = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                    const unsigned int n = si_->getStateDimension();
                    fcl::Vector3d p(values[0], n > 1 ? values[1] : 0.0, n > 2 ? values[2] : 0.0);
                    fcl::Transform3d pose = fcl::Transform3d::Identity();
                    pose.translation() = p;
                    probe_.setTransform(pose);
                    probe_.computeAABB();
                    return !scene_->collides(probe_);
                }

            private:
                SceneGeometryPtr scene_;
                double radius_;
                // isValid is const in OMPL's interface, but the probe is this checker's scratch space.
                mutable fcl::CollisionObjectd probe_;
            };

            class PointRobotWorld : public PlanningWorld
            {
            public:
                PointRobotWorld(SceneGeometryPtr scene, const v1::PointRobot &robot)
                    : scene_(std::move(scene)), robot_(robot)
                {
                    std::ostringstream key;
                    key.precision(17);
                    key << "scene:" << scene_->id() << "/point:" << robot_.dimension() << ":" << robot_.radius();
                    for (int i = 0; i < robot_.lower_size(); ++i)
                    {
                        key << ":" << robot_.lower(i) << "," << robot_.upper(i);
                    }
                    key_ = key.str();
                    label_ = "scene:" + scene_->id().substr(0, 12);
                    for (unsigned int i = 0; i < robot_.dimension(); ++i)
                    {
                        jointNames_.push_back(i < 3 ? std::string(1, static_cast<char>('x' + i))
                                                    : "q" + std::to_string(i));
                    }
                }

                const std::string &key() const override { return key_; }
                const std::string &label() const override { return label_; }
                const std::vector<std::string> &jointNames() const override { return jointNames_; }
                bool hasDefaultQuery() const override { return false; }

                ompl::geometric::SimpleSetupPtr makeSetup() const override
                {
                    const unsigned int n = robot_.dimension();
                    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(n);
                    ompl::base::RealVectorBounds bounds(n);
                    const fcl::AABBd &workspace = scene_->workspace();
                    for (unsigned int i = 0; i < n; ++i)
                    {
                        if (robot_.lower_size() != 0)
                        {
                            bounds.setLow(i, robot_.lower(static_cast<int>(i)));
                            bounds.setHigh(i, robot_.upper(static_cast<int>(i)));
                        }
                        else if (i < 3)
                        {
                            bounds.setLow(i, workspace.min_[i]);
                            bounds.setHigh(i, workspace.max_[i]);
                        }
                        else
                        {
                            bounds.setLow(i, 0.0);
                            bounds.setHigh(i, 1.0);
                        }
                        space->setDimensionName(i, jointNames_[i]);
                    }
                    space->setBounds(bounds);
                    auto setup = std::make_shared<ompl::geometric::SimpleSetup>(space);
                    const auto &si = setup->getSpaceInformation();
                    setup->setStateValidityChecker(
                        std::make_shared<PointRobotValidityChecker>(si, scene_, robot_.radius()));
                    // Half a percent of the widest extent: fine enough for scenes whose obstacles are not
                    // much thinner than that, and cheap enough for interactive budgets.
                    si->setStateValidityCheckingResolution(0.005);
                    si->setup();
                    return setup;
                }

            private:
                SceneGeometryPtr scene_;
                v1::PointRobot robot_;
                std::string key_;
                std::string label_;
                std::vector<std::string> jointNames_;
            };
        }  // namespace

        PlanningWorldPtr makeProblemWorld(problems::ProblemPtr problem, const std::string &key)
        {
            return std::make_shared<ProblemWorld>(std::move(problem), key);
        }

        PlanningWorldPtr makePointRobotWorld(SceneGeometryPtr scene, const v1::PointRobot &robot)
        {
            return std::make_shared<PointRobotWorld>(std::move(scene), robot);
        }
    }  // namespace server
}  // namespace gitstar
