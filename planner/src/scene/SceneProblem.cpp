#include "gitstar/planner/scene/SceneProblem.h"

#include <stdexcept>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include "gitstar/planner/informed/GuidedPathLengthObjective.h"
#include "gitstar/planner/informed/GuidedStateSampler.h"
#include "gitstar/planner/scene/BuiltinScenes.h"
#include "gitstar/planner/scene/LinearMotionGuide.h"
#include "gitstar/planner/scene/SceneLoader.h"

namespace gitstar
{
    namespace scene
    {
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
                    paths.push_back(linearMotionGuidePath(*file_.startRetreat, "start_retreat",
                                                          informed::GuideAnchor::Start, file_.start, *robot_, *si));
                }
                if (file_.goalApproach)
                {
                    paths.push_back(linearMotionGuidePath(*file_.goalApproach, "goal_approach",
                                                          informed::GuideAnchor::Goal, file_.goal, *robot_, *si));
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
