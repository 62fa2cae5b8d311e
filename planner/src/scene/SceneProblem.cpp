#include "gitstar/planner/scene/SceneProblem.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include "gitstar/planner/informed/GuidedPathLengthObjective.h"
#include "gitstar/planner/informed/GuidedStateSampler.h"
#include "gitstar/planner/robot/CartesianPath.h"
#include "gitstar/planner/robot/ChainRobot.h"
#include "gitstar/planner/scene/BuiltinScenes.h"
#include "gitstar/planner/scene/SceneLoader.h"

namespace gitstar
{
    namespace scene
    {
        namespace
        {
            std::string millimetres(double metres)
            {
                std::ostringstream out;
                out.precision(3);
                out << metres * 1000.0 << " mm";
                return out.str();
            }

            /** The waypoints of one straight-line move, checked collision-free, in the order away from the root. */
            informed::GuidePath linearMotionPath(const LinearMotionSpec &spec, const std::string &field,
                                                 informed::GuideAnchor anchor, const std::vector<double> &root,
                                                 const robot::RobotModel &robot, const ompl::base::SpaceInformation &si)
            {
                const auto *chainRobot = dynamic_cast<const robot::ChainRobot *>(&robot);
                if (chainRobot == nullptr)
                {
                    throw std::invalid_argument(field + ": only a chain robot has links to move along a line");
                }
                const robot::KinematicChain &chain = *chainRobot->chain();
                const int link = chain.linkIndex(spec.link);
                if (link < 0)
                {
                    std::string names;
                    for (const auto &candidate : chain.links())
                    {
                        names += (names.empty() ? "" : ", ") + candidate.name;
                    }
                    throw std::invalid_argument(field + ".link: the robot has no link '" + spec.link + "' (it has " +
                                                names + ")");
                }
                Eigen::Vector3d direction = spec.direction;
                if (spec.inLinkFrame)
                {
                    std::vector<Eigen::Isometry3d> frames(chain.links().size());
                    chain.forwardKinematics(root.data(), frames.data());
                    direction = frames[static_cast<std::size_t>(link)].linear() * direction;
                }
                // An approach arrives at the goal along the direction, so its waypoints lie behind the goal.
                const double sign = anchor == informed::GuideAnchor::Goal ? -1.0 : 1.0;
                const robot::StraightLineOptions options;
                std::vector<std::vector<double>> line;
                try
                {
                    line = robot::followStraightLine(chain, root, static_cast<std::size_t>(link),
                                                     sign * spec.distance * direction, options);
                }
                catch (const std::invalid_argument &error)
                {
                    throw std::invalid_argument(field + ": " + error.what());
                }
                const std::string rootName = anchor == informed::GuideAnchor::Goal ? "goal" : "start";
                ompl::base::ScopedState<> previous(si.getStateSpace()), current(si.getStateSpace());
                robot.toState(line.front(), si, previous.get());
                informed::GuidePath path{anchor, {}};
                for (std::size_t i = 1; i < line.size(); ++i)
                {
                    robot.toState(line[i], si, current.get());
                    const double travelled = std::min(spec.distance, static_cast<double>(i) * options.waypointSpacing);
                    if (!si.isValid(current.get()) || !si.checkMotion(previous.get(), current.get()))
                    {
                        throw std::invalid_argument(field + ": the robot collides within " + millimetres(travelled) +
                                                    " of the " + rootName + " along the line");
                    }
                    path.waypoints.push_back(line[i]);
                    si.copyState(previous.get(), current.get());
                }
                return path;
            }
        }  // namespace

        SceneProblem::SceneProblem(SceneFile file, const std::string &baseDirectory,
                                   const std::vector<std::string> &packagePath)
            : file_(std::move(file)),
              geometry_(FclGeometry::build(file_.scene)),
              robot_(robot::makeRobotModel(file_.robot, geometry_, baseDirectory, packagePath))
        {
            for (const auto *values : {&file_.start, &file_.goal})
            {
                if (values->size() != robot_->valueCount())
                {
                    throw std::invalid_argument(std::string(values == &file_.start ? "start" : "goal") +
                                                ": the robot needs " + std::to_string(robot_->valueCount()) +
                                                " values, got " + std::to_string(values->size()));
                }
            }
            std::vector<informed::GuidePath> paths;
            if (file_.startRetreat || file_.goalApproach)
            {
                const ompl::base::SpaceInformationPtr si = robot_->makeSpaceInformation(file_.resolution);
                if (file_.startRetreat)
                {
                    paths.push_back(linearMotionPath(*file_.startRetreat, "start_retreat", informed::GuideAnchor::Start,
                                                     file_.start, *robot_, *si));
                }
                if (file_.goalApproach)
                {
                    paths.push_back(linearMotionPath(*file_.goalApproach, "goal_approach", informed::GuideAnchor::Goal,
                                                     file_.goal, *robot_, *si));
                }
            }
            guide_ = std::make_shared<const informed::SamplingGuide>(std::move(paths));
        }

        problems::ProblemPtr SceneProblem::withoutGuide() const
        {
            auto copy = std::make_shared<SceneProblem>(*this);
            copy->file_.goalApproach.reset();
            copy->file_.startRetreat.reset();
            copy->guide_ = std::make_shared<const informed::SamplingGuide>(std::vector<informed::GuidePath>{});
            return copy;
        }

        std::string SceneProblem::name() const
        {
            return file_.name.empty() ? std::string("scene") : file_.name;
        }

        std::string SceneProblem::label() const
        {
            return name() + "-" + file_.scene->hash().substr(0, 8);
        }

        unsigned int SceneProblem::dimension() const
        {
            return robot_->valueCount();
        }

        double SceneProblem::defaultBudget() const
        {
            return file_.budget;
        }

        ompl::geometric::SimpleSetupPtr SceneProblem::makeSetup() const
        {
            const ompl::base::SpaceInformationPtr si = robot_->makeSpaceInformation(file_.resolution);
            auto setup = std::make_shared<ompl::geometric::SimpleSetup>(si);
            ompl::base::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
            robot_->toState(file_.start, *si, start.get());
            robot_->toState(file_.goal, *si, goal.get());
            setup->setStartAndGoalStates(start, goal);
            std::shared_ptr<ompl::base::OptimizationObjective> objective;
            if (guide_->empty())
            {
                objective = std::make_shared<ompl::base::PathLengthOptimizationObjective>(si);
            }
            else
            {
                objective = std::make_shared<informed::GuidedPathLengthObjective>(si, guide_);
                informed::GuidedStateSampler::install(*si->getStateSpace(), guide_);
            }
            objective->setCostThreshold(ompl::base::Cost(0.0));
            setup->setOptimizationObjective(objective);
            return setup;
        }

        problems::ProblemPtr makeSceneProblem(const std::string &nameOrFile,
                                              const std::vector<std::string> &packagePath)
        {
            const std::string yaml = builtinSceneYaml(nameOrFile);
            if (!yaml.empty())
            {
                return std::make_shared<const SceneProblem>(parseSceneYaml(yaml, "."), ".");
            }
            const auto endsWith = [&](const std::string &suffix)
            {
                return nameOrFile.size() >= suffix.size() &&
                       nameOrFile.compare(nameOrFile.size() - suffix.size(), suffix.size(), suffix) == 0;
            };
            if (!endsWith(".yaml") && !endsWith(".yml"))
            {
                std::string known;
                for (const auto &name : builtinSceneNames())
                {
                    known += (known.empty() ? "" : ", ") + name;
                }
                throw std::invalid_argument("problem: unknown scene '" + nameOrFile + "' (expected " + known +
                                            " or a .yaml scene file)");
            }
            SceneFile file = loadSceneFile(nameOrFile, packagePath);
            const auto slash = nameOrFile.find_last_of('/');
            const std::string base = slash == std::string::npos ? "." : nameOrFile.substr(0, slash);
            return std::make_shared<const SceneProblem>(std::move(file), base, packagePath);
        }
    }  // namespace scene
}  // namespace gitstar
