#pragma once

#include <memory>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerStatus.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include "gitstar/planner/informed/EngineParameters.h"
#include "gitstar/planner/informed/EngineStatistics.h"
#include "gitstar/planner/informed/ForwardPolicy.h"
#include "gitstar/planner/informed/ForwardQueue.h"
#include "gitstar/planner/informed/RandomGeometricGraph.h"
#include "gitstar/planner/informed/ReverseKey.h"
#include "gitstar/planner/informed/ReverseQueue.h"
#include "gitstar/planner/informed/SearchFeatures.h"
#include "gitstar/planner/informed/SparseCollisionChecker.h"

namespace gitstar
{
    namespace informed
    {
        /** The EIT*-family search engine (see docs: eitstar.md §1). A reverse search with sparse collision checks
            computes cost- and effort-to-go heuristics over an informed random geometric graph; a forward search
            with full checks grows the solution tree, ordered by those heuristics. What distinguishes EIT* from
            GIT* is injected: the reverse-queue key, the forward policy (inflation and truncation) and optional
            search features. The engine is not an OMPL planner itself; InformedTreePlanner adapts it.

            Costs are handled as doubles that add and compare with <, as for every objective that OMPL's informed
            samplers support (path length in particular). ĉ comes from motionCostHeuristic, c from motionCost and,
            because OMPL 1.5.2 has no motionCostBestEstimate, the best estimate c̃ equals ĉ. Edge costs are assumed
            symmetric: the graph is undirected. */
        class Engine
        {
        public:
            /** owner provides the space information, problem definition and name; it must outlive the engine. */
            Engine(const ompl::base::Planner &owner, ReverseKeyPtr key, ForwardPolicyPtr policy,
                   SearchFeaturesPtr features);
            ~Engine();
            Engine(const Engine &) = delete;
            Engine &operator=(const Engine &) = delete;

            EngineParameters &parameters() { return parameters_; }
            const EngineParameters &parameters() const { return parameters_; }

            /** Plans until ptc fires or the solution is provably optimal; may be called again to keep improving. */
            ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc);

            /** Forgets the query and the graph; the next solve starts over (possibly on a new problem). */
            void clear();

            /** Forward tree as planner data. */
            void getPlannerData(ompl::base::PlannerData &data) const;

            /** c_best; safe to call from any thread. */
            double bestCost() const { return statistics_.bestCost.load(std::memory_order_relaxed); }

            const EngineStatistics &statistics() const { return statistics_; }

            /** Introspection for tests and tools. */
            unsigned int currentSparseLevel() const { return sparseChecks_; }
            std::size_t numStates() const { return graph_ ? graph_->numStates() : 0u; }
            const ReverseKey &reverseKey() const { return *key_; }
            const ForwardPolicy &forwardPolicy() const { return *policy_; }

        private:
            // Setup and query intake (Engine.cpp).
            void ensureProblem();
            bool updateStartsAndGoals(const ompl::base::PlannerTerminationCondition &ptc, bool waitForGoal);
            void iterate();
            bool continueSolving() const;
            void improveApproximation();
            void pruneGraph();
            void updatePolicyFactors();
            void updateExactSolution(StateId goal);
            void reportApproximateSolution();
            std::shared_ptr<ompl::geometric::PathGeometric> pathTo(StateId state) const;
            const std::vector<Neighbour> &expand(StateId state);
            EdgeCheckResult checkEdge(StateId source, StateId target, std::uint32_t segments, std::uint32_t checks);

            // Reverse search (EngineReverseSearch.cpp).
            bool continueReverseSearch() const;
            void iterateReverseSearch();
            /** Drops the reverse tree and queue; with rootAtGoals, re-roots at the goals and expands them. */
            void restartReverseSearch(bool rootAtGoals);
            void expandReverse(StateId state, StateId skip);
            void setReverseParent(StateId child, StateId parent);
            void closeState(StateId state);
            void fillTerms(StateId source, StateId target, const Neighbour &edge, ReverseEdgeTerms &terms) const;

            // Forward search (EngineForwardSearch.cpp).
            bool continueForwardSearch() const;
            void iterateForwardSearch();
            void expandForward(StateId state);
            void insertOrUpdateForward(StateId source, const Neighbour &edge);
            void removeForward(ForwardQueue::Handle handle);
            void rekeyForward(ForwardQueue::Handle handle);
            void rekeyAllForward();
            void setForwardParent(StateId child, StateId parent, double edgeCost);
            void propagateCostToCome(StateId root);
            void detachForwardSubtree(StateId root);

            const ompl::base::Planner &owner_;
            ReverseKeyPtr key_;
            ForwardPolicyPtr policy_;
            SearchFeaturesPtr features_;
            EngineParameters parameters_;
            EngineStatistics statistics_;

            ompl::base::SpaceInformationPtr si_;
            ompl::base::ProblemDefinitionPtr pdef_;
            ompl::base::OptimizationObjectivePtr objective_;
            std::unique_ptr<ompl::base::PlannerInputStates> inputStates_;
            std::unique_ptr<RandomGeometricGraph> graph_;
            std::unique_ptr<SparseCollisionChecker> checker_;
            ForwardQueue forwardQueue_;
            ReverseQueue reverseQueue_;

            const ompl::base::PlannerTerminationCondition *ptc_{nullptr};
            double bestCost_{kInfiniteCost};
            StateId bestGoal_{kNoState};
            bool objectiveSatisfied_{false};
            double approximateDistance_{kInfiniteCost};
            double inflation_{kInfiniteCost};
            double truncation_{1.0};
            unsigned int sparseChecks_{1u};
            /** Number of forward-queue edges whose target is not closed in the current reverse search. */
            std::size_t openTargets_{0u};
            /** States in the current reverse tree, so that a restart resets exactly them. */
            std::vector<StateId> reverseTreeStates_;

            // Scratch buffers, reused to keep the searches allocation-free.
            std::vector<Neighbour> expansion_;
            std::vector<StateId> expansionIds_;
            std::vector<StateId> stack_;
            std::vector<StateId> prunable_;
            std::vector<ForwardQueue::Handle> handles_;
            std::uint32_t stamp_{0u};
            std::uint64_t checkerBaseline_{0u};
            unsigned int goalsFromInput_{0u};
            bool needsPotential_{false};
            bool needsImportance_{false};
        };
    }  // namespace informed
}  // namespace gitstar
