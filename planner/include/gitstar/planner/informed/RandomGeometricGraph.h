#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/util/RandomNumbers.h>

#include "gitstar/planner/informed/MotionResolution.h"
#include "gitstar/planner/informed/SearchFeatures.h"
#include "gitstar/planner/informed/State.h"
#include "gitstar/planner/informed/Types.h"

namespace gitstar
{
    namespace informed
    {
        /** The edge-implicit random geometric graph: the states (starts, goals and informed samples, drawn in
            batches), their a-priori bounds, the nearest-neighbour structure that defines edges, and what collision
            checking has learnt about edges. It knows nothing about the searches beyond the tree links stored in
            each State, which the engine maintains.

            States are kept in a vector indexed by StateId; ids of pruned states are reused. References to State
            stay valid until the next call that adds states (addStart, addGoal, addPendingSamples). */
        class RandomGeometricGraph
        {
        public:
            RandomGeometricGraph(ompl::base::SpaceInformationPtr si, SearchFeatures *features);
            ~RandomGeometricGraph();
            RandomGeometricGraph(const RandomGeometricGraph &) = delete;
            RandomGeometricGraph &operator=(const RandomGeometricGraph &) = delete;

            /** Forgets every state. Keeps the allocated OMPL states for reuse. */
            void clear();

            /** Uses this problem's objective and goal; clears the graph. */
            void setProblem(const ompl::base::ProblemDefinitionPtr &pdef);

            void setRadiusFactor(double factor) { radiusFactor_ = factor; }
            void setUseKNearest(bool useKNearest) { useKNearest_ = useKNearest; }
            /** Whether starts and goals are always each other's neighbours. */
            void setConnectStartsToGoals(bool connect) { connectStartsToGoals_ = connect; }
            /** Non-zero: every sample of the next problems comes from an RNG seeded with this at setProblem, so
                the same seed gives the same samples in any process (path length in R^n; other objectives keep
                OMPL's process-seeded sampler). 0: OMPL's samplers, as upstream. */
            void setSeed(std::uint32_t seed) { seed_ = seed; }

            /** Adds a start or goal (copied). Call startsOrGoalsChanged() once after adding a group of them. */
            StateId addStart(const ompl::base::State *state);
            StateId addGoal(const ompl::base::State *state);

            /** Recomputes every state's a-priori bounds and the sampler after starts or goals changed. */
            void startsOrGoalsChanged();

            const std::vector<StateId> &starts() const { return starts_; }
            const std::vector<StateId> &goals() const { return goals_; }

            State &state(StateId id) { return states_[id]; }
            const State &state(StateId id) const { return states_[id]; }

            /** One past the largest id in use. */
            std::size_t idBound() const { return states_.size(); }

            /** Number of live states: N, the "number of samples". */
            std::size_t numStates() const { return numAlive_; }

            /** Draws informed samples until batchSize valid, unprunable ones are pending. Returns false if ptc fired
                first; the pending samples are kept for the next call. */
            bool sampleBatch(std::size_t batchSize, double bestCost, bool pruneSamples,
                             const ompl::base::PlannerTerminationCondition &ptc);

            /** Number of samples waiting to be added. */
            std::size_t numPendingSamples() const { return pending_.size(); }

            /** Moves the pending samples into the graph and starts a new neighbour epoch. */
            void addPendingSamples(double bestCost);

            /** States (not starts or goals) that cannot lie on a path better than bestCost. */
            void collectPrunable(double bestCost, std::vector<StateId> &prunable) const;

            /** Removes states from the graph. Their tree links must already be detached. */
            void removeStates(const std::vector<StateId> &ids);

            /** The RGG neighbours of a state for the current epoch (k-nearest or r-disc), without itself,
                blacklisted edges and goal-goal pairs. Cached until the epoch changes. */
            const std::vector<Neighbour> &neighbours(StateId id);

            /** A Neighbour entry for an arbitrary edge from -> to, e.g. a tree edge. */
            Neighbour makeNeighbour(StateId from, StateId to) const;

            /** Current number of neighbours k (k-nearest) and radius r (r-disc). */
            unsigned int numNeighbours() const { return k_; }
            double radius() const { return radius_; }

            /** Edge memory. */
            const EdgeRecord *findEdge(StateId a, StateId b) const;
            void setChecksDone(StateId a, StateId b, std::uint32_t checksDone);
            void markValid(StateId a, StateId b);
            /** Blacklists the edge and drops each endpoint from the other's neighbour cache. */
            void markInvalid(StateId a, StateId b);

            /** ē(a,b): checks still needed on the edge at full resolution. */
            Effort edgeEffort(StateId a, StateId b, std::uint32_t segments) const;

            /** Smallest a-priori cost between any start and any goal. */
            double minPossibleCost() const { return minPossibleCost_; }

            std::uint64_t numSampledStates() const { return numSampled_; }
            std::uint64_t numNearestNeighbourCalls() const { return numNearestNeighbourCalls_; }

        private:
            struct PendingSample
            {
                ompl::base::State *raw;
                double costToComeLowerBound;
                double costToGoLowerBound;
                Effort effortToComeLowerBound;
            };

            StateId allocateState(ompl::base::State *raw);
            /** Adds a start (isStart) or a goal: the shared part of addStart and addGoal. */
            StateId addRoot(const ompl::base::State *state, bool isStart);
            ompl::base::State *allocateRaw();
            void computeLowerBounds(const ompl::base::State *raw, double &costToCome, double &costToGo,
                                    Effort &effortToCome) const;
            EdgeRecord &ensureEdge(StateId a, StateId b);
            EdgeRecord *findEdgeMutable(StateId a, StateId b);
            void updateConnectionParameters(double bestCost);
            void rebuildNearestNeighbours();
            /** Records that states were added to the nearest-neighbour structure in a new epoch. */
            void beginEpochWithAdditions();
            void noteAdded(StateId id);
            /** Brings state.nearest up to date: incrementally from the states added since it was computed when
                that is exact and cheaper, else with a full query. */
            void updateNearest(StateId id);
            void queryNearest(StateId id);
            Neighbour makeNeighbour(StateId from, StateId to, double distance) const;
            /** The space's distance between two graph states. Nearest-neighbour queries are most of the calls, so
                in OMPL's own RealVectorStateSpace it is computed here, with the space's arithmetic (bit for bit its
                result), without two virtual calls, and reading the values from coordinates_, so that a
               nearest-neighbour query touches one packed row per state instead of a State and a separately allocated
               OMPL state (cache misses made the distance a quarter of arm planning). */
            double distance(StateId a, StateId b) const;
            /** Full-resolution segment count of the motion a -> b: the motion validator's when it states one
                (MotionResolution), else the state space's, as OMPL's DiscreteMotionValidator counts. */
            unsigned int segmentCount(const ompl::base::State *a, const ompl::base::State *b) const;

            ompl::base::SpaceInformationPtr si_;
            /** The dimension when the space is exactly OMPL's RealVectorStateSpace, else 0. */
            unsigned int realVectorDimension_{0u};
            /** The motion validator's resolution rule, if it has one; looked up per problem, since the
                validator may be replaced after the planner is made. */
            const MotionResolution *motionResolution_{nullptr};
            SearchFeatures *features_;
            ompl::base::ProblemDefinitionPtr pdef_;
            ompl::base::OptimizationObjectivePtr objective_;
            std::uint32_t seed_{0u};
            /** Seeded afresh for every problem so that a reused planner repeats itself. Declared before the sampler
             * that uses it. */
            std::unique_ptr<ompl::RNG> rng_;
            ompl::base::InformedSamplerPtr sampler_;
            std::unique_ptr<ompl::NearestNeighborsGNATNoThreadSafety<StateId>> nn_;

            std::vector<State> states_;
            /** With realVectorDimension_ != 0: the values of state id at [id * dimension, (id + 1) * dimension). */
            std::vector<double> coordinates_;
            std::vector<StateId> freeIds_;
            std::vector<ompl::base::State *> freeRaw_;
            std::vector<StateId> starts_;
            std::vector<StateId> goals_;
            std::vector<PendingSample> pending_;
            ompl::base::State *candidate_{nullptr};
            std::size_t numAlive_{0u};

            double radiusFactor_{1.001};
            bool useKNearest_{true};
            bool connectStartsToGoals_{true};
            unsigned int k_{0u};
            /** The k neighbourhoods are computed and kept for: at least k_, so they stay extendable as k grows. */
            unsigned int storedK_{0u};
            double radius_{0.0};
            std::uint64_t tag_{1u};
            double minPossibleCost_{kInfiniteCost};

            /** States added to the structure, in epoch order, for incremental neighbourhood updates. */
            std::vector<std::pair<std::uint64_t, StateId>> recentlyAdded_;
            /** Epoch of the last removal; neighbourhoods older than it must be validated. */
            std::uint64_t lastRemovalTag_{0u};
            /** Neighbourhoods older than this epoch cannot be updated incrementally (recentlyAdded_ was trimmed). */
            std::uint64_t oldestIncrementalTag_{0u};

            /** Distances computed by the nearest-neighbour structure, and their running mean per k-nearest query:
                the price of a fresh query that an incremental update has to beat. */
            std::uint64_t numTreeDistances_{0u};
            double meanQueryCost_{1500.0};

            std::uint64_t numSampled_{0u};
            std::uint64_t numNearestNeighbourCalls_{0u};
            std::vector<StateId> nnScratch_;
        };
    }  // namespace informed
}  // namespace gitstar
