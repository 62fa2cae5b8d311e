#include "gitstar/planner/informed/InformedTreePlanner.h"

#include <string>

namespace gitstar
{
    namespace informed
    {
        InformedTreePlanner::InformedTreePlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name,
                                                 ReverseKeyPtr key, ForwardPolicyPtr policy, SearchFeaturesPtr features)
            : ompl::base::Planner(si, name),
              engine_(std::make_unique<Engine>(*this, std::move(key), std::move(policy), std::move(features)))
        {
            specs_.recognizedGoal = ompl::base::GOAL_SAMPLEABLE_REGION;
            specs_.multithreaded = false;
            specs_.approximateSolutions = true;
            specs_.optimizingPaths = true;
            specs_.directed = true;
            specs_.provingSolutionNonExistence = false;
            specs_.canReportIntermediateSolutions = true;

            declareParam<unsigned int>("batch_size", this, &InformedTreePlanner::setBatchSize,
                                       &InformedTreePlanner::getBatchSize, "1:1:10000");
            declareParam<double>("rewire_factor", this, &InformedTreePlanner::setRadiusFactor,
                                 &InformedTreePlanner::getRadiusFactor, "1.0:0.01:3.0");
            declareParam<bool>("use_k_nearest", this, &InformedTreePlanner::setUseKNearest,
                               &InformedTreePlanner::getUseKNearest, "0,1");
            declareParam<bool>("use_graph_pruning", this, &InformedTreePlanner::enablePruning,
                               &InformedTreePlanner::isPruningEnabled, "0,1");
            declareParam<bool>("find_approximate_solutions", this, &InformedTreePlanner::trackApproximateSolutions,
                               &InformedTreePlanner::areApproximateSolutionsTracked, "0,1");
            declareParam<unsigned int>("set_max_num_goals", this, &InformedTreePlanner::setMaxNumberOfGoals,
                                       &InformedTreePlanner::getMaxNumberOfGoals, "1:1:1000");
            declareParam<unsigned int>("initial_num_sparse_collision_checks", this,
                                       &InformedTreePlanner::setInitialNumberOfSparseCollisionChecks,
                                       &InformedTreePlanner::getInitialNumberOfSparseCollisionChecks, "1:1:1000");
            declareParam<bool>("connect_starts_to_goals", this, &InformedTreePlanner::setConnectStartsToGoals,
                               &InformedTreePlanner::getConnectStartsToGoals, "0,1");
            declareParam<unsigned int>("seed", this, &InformedTreePlanner::setSeed, &InformedTreePlanner::getSeed,
                                       "0:1:4294967295");

            const Engine *engine = engine_.get();
            addPlannerProgressProperty("iterations INTEGER",
                                       [engine] { return std::to_string(engine->statistics().iterations.get()); });
            addPlannerProgressProperty("best cost DOUBLE", [engine] { return ompl::toString(engine->bestCost()); });
            addPlannerProgressProperty("state collision checks INTEGER", [engine]
                                       { return std::to_string(engine->statistics().sampledStateChecks.get()); });
            addPlannerProgressProperty("edge collision checks INTEGER", [engine]
                                       { return std::to_string(engine->statistics().fullyCheckedEdges.get()); });
            addPlannerProgressProperty("nearest neighbour calls INTEGER", [engine]
                                       { return std::to_string(engine->statistics().nearestNeighbourCalls.get()); });
            addPlannerProgressProperty("edge state checks INTEGER",
                                       [engine] { return std::to_string(engine->statistics().edgeStateChecks.get()); });
        }

        InformedTreePlanner::~InformedTreePlanner() = default;

        void InformedTreePlanner::setup()
        {
            ompl::base::Planner::setup();
        }

        ompl::base::PlannerStatus InformedTreePlanner::solve(const ompl::base::PlannerTerminationCondition &ptc)
        {
            checkValidity();
            return engine_->solve(ptc);
        }

        void InformedTreePlanner::clear()
        {
            ompl::base::Planner::clear();
            engine_->clear();
        }

        void InformedTreePlanner::clearQuery()
        {
            ompl::base::Planner::clearQuery();
            engine_->clear();
        }

        void InformedTreePlanner::getPlannerData(ompl::base::PlannerData &data) const
        {
            ompl::base::Planner::getPlannerData(data);
            engine_->getPlannerData(data);
        }

        ompl::base::Cost InformedTreePlanner::bestCost() const
        {
            return ompl::base::Cost(engine_->bestCost());
        }

        void InformedTreePlanner::setBatchSize(unsigned int batchSize)
        {
            engine_->parameters().batchSize = std::max(1u, batchSize);
        }
        unsigned int InformedTreePlanner::getBatchSize() const
        {
            return engine_->parameters().batchSize;
        }
        void InformedTreePlanner::setRadiusFactor(double factor)
        {
            engine_->parameters().radiusFactor = factor;
        }
        double InformedTreePlanner::getRadiusFactor() const
        {
            return engine_->parameters().radiusFactor;
        }
        void InformedTreePlanner::setUseKNearest(bool useKNearest)
        {
            engine_->parameters().useKNearest = useKNearest;
        }
        bool InformedTreePlanner::getUseKNearest() const
        {
            return engine_->parameters().useKNearest;
        }
        void InformedTreePlanner::enablePruning(bool prune)
        {
            engine_->parameters().usePruning = prune;
        }
        bool InformedTreePlanner::isPruningEnabled() const
        {
            return engine_->parameters().usePruning;
        }
        void InformedTreePlanner::trackApproximateSolutions(bool track)
        {
            engine_->parameters().trackApproximateSolutions = track;
        }
        bool InformedTreePlanner::areApproximateSolutionsTracked() const
        {
            return engine_->parameters().trackApproximateSolutions;
        }
        void InformedTreePlanner::setMaxNumberOfGoals(unsigned int numGoals)
        {
            engine_->parameters().maxNumGoals = std::max(1u, numGoals);
        }
        unsigned int InformedTreePlanner::getMaxNumberOfGoals() const
        {
            return engine_->parameters().maxNumGoals;
        }
        void InformedTreePlanner::setInitialNumberOfSparseCollisionChecks(unsigned int numChecks)
        {
            engine_->parameters().initialNumSparseCollisionChecks = std::max(1u, numChecks);
        }
        unsigned int InformedTreePlanner::getInitialNumberOfSparseCollisionChecks() const
        {
            return engine_->parameters().initialNumSparseCollisionChecks;
        }
        void InformedTreePlanner::setConnectStartsToGoals(bool connect)
        {
            engine_->parameters().connectStartsToGoals = connect;
        }
        bool InformedTreePlanner::getConnectStartsToGoals() const
        {
            return engine_->parameters().connectStartsToGoals;
        }
        void InformedTreePlanner::setSeed(unsigned int seed)
        {
            engine_->parameters().seed = seed;
        }
        unsigned int InformedTreePlanner::getSeed() const
        {
            return engine_->parameters().seed;
        }
    }  // namespace informed
}  // namespace gitstar
