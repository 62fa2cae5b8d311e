#include "gitstar/planner/informed/RandomGeometricGraph.h"

#include <algorithm>
#include <cmath>
#include <typeinfo>

#include <ompl/base/Goal.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/GeometricEquations.h>

#include "gitstar/planner/informed/GuidedInformedSampler.h"
#include "gitstar/planner/informed/GuidedPathLengthObjective.h"
#include "gitstar/planner/informed/SeededPathLengthSampler.h"

namespace gitstar
{
    namespace informed
    {
        namespace
        {
            /** The reference implementation gives the informed sampler this many tries per draw. */
            constexpr unsigned int kSamplerMaxCalls = 100u;
            /** What a fresh nearest-neighbour query is assumed to cost, in distances, before one was measured. */
            constexpr double kInitialQueryCost = 1500.0;
            /** Weight of the newest query in the running mean of the query cost. */
            constexpr double kQueryCostSmoothing = 1.0 / 32.0;
            /** How many recently added states to remember for incremental updates, at least. */
            constexpr std::size_t kRecentlyAddedCapacity = 8192u;
            /** Samples are drawn in short runs between polls of the termination condition. */
            constexpr unsigned int kTerminationPollInterval = 8u;

            std::unique_ptr<ompl::NearestNeighborsGNATNoThreadSafety<StateId>> makeNearestNeighbours()
            {
                // The reference's GNAT shape: degree 8 (4..12), 50 points per leaf, no rebalancing.
                return std::make_unique<ompl::NearestNeighborsGNATNoThreadSafety<StateId>>(8u, 4u, 12u, 50u, 500u,
                                                                                           false);
            }
        }  // namespace

        RandomGeometricGraph::RandomGeometricGraph(ompl::base::SpaceInformationPtr si, SearchFeatures *features)
            : si_(std::move(si)), features_(features), nn_(makeNearestNeighbours())
        {
            const ompl::base::StateSpace &space = *si_->getStateSpace();
            // Only OMPL's own class: a subclass may measure differently.
            if (typeid(space) == typeid(ompl::base::RealVectorStateSpace))
            {
                realVectorDimension_ = space.getDimension();
            }
            nn_->setDistanceFunction(
                [this](const StateId &a, const StateId &b)
                {
                    ++numTreeDistances_;
                    return distance(a, b);
                });
        }

        unsigned int RandomGeometricGraph::segmentCount(const ompl::base::State *a, const ompl::base::State *b) const
        {
            const unsigned int count = motionResolution_ != nullptr ? motionResolution_->segmentCount(a, b)
                                                                    : si_->getStateSpace()->validSegmentCount(a, b);
            return std::max(1u, count);
        }

        double RandomGeometricGraph::distance(StateId a, StateId b) const
        {
            if (realVectorDimension_ == 0u)
            {
                return si_->distance(states_[a].raw, states_[b].raw);
            }
            // RealVectorStateSpace::distance's arithmetic, in its order, on the packed copy of the values.
            const double *x = &coordinates_[static_cast<std::size_t>(a) * realVectorDimension_];
            const double *y = &coordinates_[static_cast<std::size_t>(b) * realVectorDimension_];
            double sum = 0.0;
            for (unsigned int d = 0u; d < realVectorDimension_; ++d)
            {
                const double difference = x[d] - y[d];
                sum += difference * difference;
            }
            return std::sqrt(sum);
        }

        RandomGeometricGraph::~RandomGeometricGraph()
        {
            clear();
            for (ompl::base::State *raw : freeRaw_)
            {
                si_->freeState(raw);
            }
            if (candidate_ != nullptr)
            {
                si_->freeState(candidate_);
            }
        }

        void RandomGeometricGraph::clear()
        {
            nn_->clear();
            for (State &state : states_)
            {
                if (state.raw != nullptr)
                {
                    freeRaw_.push_back(state.raw);
                }
            }
            for (const PendingSample &sample : pending_)
            {
                freeRaw_.push_back(sample.raw);
            }
            pending_.clear();
            states_.clear();
            coordinates_.clear();
            freeIds_.clear();
            starts_.clear();
            goals_.clear();
            numAlive_ = 0u;
            k_ = 0u;
            storedK_ = 0u;
            meanQueryCost_ = kInitialQueryCost;
            radius_ = 0.0;
            ++tag_;
            recentlyAdded_.clear();
            lastRemovalTag_ = tag_;
            oldestIncrementalTag_ = tag_;
            minPossibleCost_ = kInfiniteCost;
            numSampled_ = 0u;
            numNearestNeighbourCalls_ = 0u;
            sampler_.reset();
        }

        void RandomGeometricGraph::setProblem(const ompl::base::ProblemDefinitionPtr &pdef)
        {
            clear();
            pdef_ = pdef;
            objective_ = pdef->getOptimizationObjective();
            motionResolution_ = dynamic_cast<const MotionResolution *>(si_->getMotionValidator().get());
            rng_.reset();
            if (seed_ != 0u)
            {
                rng_ = std::make_unique<ompl::RNG>();
                rng_->setLocalSeed(seed_);
            }
        }

        ompl::base::State *RandomGeometricGraph::allocateRaw()
        {
            if (freeRaw_.empty())
            {
                return si_->allocState();
            }
            ompl::base::State *raw = freeRaw_.back();
            freeRaw_.pop_back();
            return raw;
        }

        StateId RandomGeometricGraph::allocateState(ompl::base::State *raw)
        {
            StateId id;
            if (freeIds_.empty())
            {
                id = static_cast<StateId>(states_.size());
                states_.emplace_back();
            }
            else
            {
                id = freeIds_.back();
                freeIds_.pop_back();
            }
            if (realVectorDimension_ != 0u)
            {
                const std::size_t offset = static_cast<std::size_t>(id) * realVectorDimension_;
                if (coordinates_.size() < offset + realVectorDimension_)
                {
                    coordinates_.resize(offset + realVectorDimension_);
                }
                const double *values = raw->as<ompl::base::RealVectorStateSpace::StateType>()->values;
                std::copy(values, values + realVectorDimension_, coordinates_.begin() + static_cast<long>(offset));
            }
            State &state = states_[id];
            state.raw = raw;
            state.alive = true;
            state.isStart = false;
            state.isGoal = false;
            state.neighbourTag = 0u;
            state.nearest.clear();
            state.nearestK = 0u;
            ++numAlive_;
            return id;
        }

        StateId RandomGeometricGraph::addStart(const ompl::base::State *state)
        {
            return addRoot(state, true);
        }

        StateId RandomGeometricGraph::addGoal(const ompl::base::State *state)
        {
            return addRoot(state, false);
        }

        StateId RandomGeometricGraph::addRoot(const ompl::base::State *state, bool isStart)
        {
            ompl::base::State *raw = allocateRaw();
            si_->copyState(raw, state);
            const StateId id = allocateState(raw);
            (isStart ? states_[id].isStart : states_[id].isGoal) = true;
            (isStart ? starts_ : goals_).push_back(id);
            nn_->add(id);
            beginEpochWithAdditions();
            noteAdded(id);
            if (features_ != nullptr)
            {
                features_->onStateAdded(id, raw);
            }
            return id;
        }

        void RandomGeometricGraph::computeLowerBounds(const ompl::base::State *raw, double &costToCome,
                                                      double &costToGo, Effort &effortToCome) const
        {
            costToCome = kInfiniteCost;
            effortToCome = kUnknownEffort;
            for (const StateId start : starts_)
            {
                const ompl::base::State *startRaw = states_[start].raw;
                costToCome = std::min(costToCome, objective_->motionCostHeuristic(startRaw, raw).value());
                effortToCome = std::min(effortToCome, static_cast<Effort>(segmentCount(startRaw, raw)));
            }
            costToGo = objective_->costToGo(raw, pdef_->getGoal().get()).value();
        }

        void RandomGeometricGraph::startsOrGoalsChanged()
        {
            for (State &state : states_)
            {
                if (state.alive)
                {
                    computeLowerBounds(state.raw, state.costToComeLowerBound, state.costToGoLowerBound,
                                       state.effortToComeLowerBound);
                }
            }
            for (const StateId goal : goals_)
            {
                states_[goal].costToGoLowerBound = 0.0;
            }
            minPossibleCost_ = kInfiniteCost;
            for (const StateId start : starts_)
            {
                for (const StateId goal : goals_)
                {
                    minPossibleCost_ =
                        std::min(minPossibleCost_,
                                 objective_->motionCostHeuristic(states_[start].raw, states_[goal].raw).value());
                }
            }
            if (!starts_.empty() && !goals_.empty())
            {
                if (rng_ && SeededPathLengthSampler::supports(pdef_))
                {
                    std::vector<const ompl::base::State *> starts;
                    std::vector<const ompl::base::State *> goals;
                    for (const StateId start : starts_)
                    {
                        starts.push_back(states_[start].raw);
                    }
                    for (const StateId goal : goals_)
                    {
                        goals.push_back(states_[goal].raw);
                    }
                    sampler_ = std::make_shared<SeededPathLengthSampler>(pdef_, kSamplerMaxCalls, starts, goals, *rng_);
                    // The objective's own allocator would wrap OMPL's sampler; wrap ours the same way.
                    if (const auto *guided = dynamic_cast<const GuidedPathLengthObjective *>(objective_.get()))
                    {
                        sampler_ =
                            std::make_shared<GuidedInformedSampler>(pdef_, kSamplerMaxCalls, sampler_, guided->guide());
                    }
                }
                else
                {
                    sampler_ = objective_->allocInformedStateSampler(pdef_, kSamplerMaxCalls);
                }
            }
            ++tag_;
        }

        bool RandomGeometricGraph::sampleBatch(std::size_t batchSize, double bestCost, bool pruneSamples,
                                               const ompl::base::PlannerTerminationCondition &ptc)
        {
            if (!sampler_)
            {
                return false;
            }
            const ompl::base::Cost maxCost(bestCost);
            unsigned int sincePoll = 0u;
            while (pending_.size() < batchSize)
            {
                if (++sincePoll == kTerminationPollInterval)
                {
                    sincePoll = 0u;
                    if (ptc())
                    {
                        return false;
                    }
                }
                if (candidate_ == nullptr)
                {
                    candidate_ = allocateRaw();
                }
                // A direct informed sampler can fail to find an in-bounds sample within its call budget (likely in
                // high dimensions with a long, thin ellipse). Such a draw produced no sample at all.
                if (!sampler_->sampleUniform(candidate_, maxCost))
                {
                    continue;
                }
                ++numSampled_;
                if (!si_->isValid(candidate_))
                {
                    if (features_ != nullptr)
                    {
                        features_->onInvalidSample(candidate_);
                    }
                    continue;
                }
                PendingSample sample{candidate_, 0.0, 0.0, 0u};
                computeLowerBounds(candidate_, sample.costToComeLowerBound, sample.costToGoLowerBound,
                                   sample.effortToComeLowerBound);
                if (pruneSamples && sample.costToComeLowerBound + sample.costToGoLowerBound > bestCost)
                {
                    continue;
                }
                pending_.push_back(sample);
                candidate_ = nullptr;
            }
            return true;
        }

        void RandomGeometricGraph::addPendingSamples(double bestCost)
        {
            const ompl::base::GoalPtr &goal = pdef_->getGoal();
            nnScratch_.clear();
            beginEpochWithAdditions();
            for (const PendingSample &sample : pending_)
            {
                const StateId id = allocateState(sample.raw);
                noteAdded(id);
                State &state = states_[id];
                state.costToComeLowerBound = sample.costToComeLowerBound;
                state.costToGoLowerBound = sample.costToGoLowerBound;
                state.effortToComeLowerBound = sample.effortToComeLowerBound;
                if (goal->isSatisfied(sample.raw))
                {
                    state.isGoal = true;
                    state.costToGoLowerBound = 0.0;
                    goals_.push_back(id);
                }
                nnScratch_.push_back(id);
                if (features_ != nullptr)
                {
                    features_->onStateAdded(id, sample.raw);
                }
            }
            pending_.clear();
            nn_->add(nnScratch_);
            updateConnectionParameters(bestCost);
        }

        void RandomGeometricGraph::collectPrunable(double bestCost, std::vector<StateId> &prunable) const
        {
            prunable.clear();
            for (StateId id = 0u; id < states_.size(); ++id)
            {
                const State &state = states_[id];
                if (state.alive && !state.isStart && !state.isGoal &&
                    state.costToComeLowerBound + state.costToGoLowerBound > bestCost)
                {
                    prunable.push_back(id);
                }
            }
        }

        void RandomGeometricGraph::removeStates(const std::vector<StateId> &ids)
        {
            if (ids.empty())
            {
                return;
            }
            for (const StateId id : ids)
            {
                State &state = states_[id];
                if (features_ != nullptr)
                {
                    features_->onStateRemoved(id);
                }
                for (const EdgeRecord &record : state.edges)
                {
                    auto &other = states_[record.neighbour].edges;
                    const auto it = std::find_if(other.begin(), other.end(),
                                                 [id](const EdgeRecord &r) { return r.neighbour == id; });
                    if (it != other.end())
                    {
                        *it = other.back();
                        other.pop_back();
                    }
                }
                state.edges.clear();
                state.neighbours.clear();
                state.forward.children.clear();
                state.reverse.children.clear();
                state.alive = false;
                freeIds_.push_back(id);
                --numAlive_;
            }
            rebuildNearestNeighbours();
            ++tag_;
            lastRemovalTag_ = tag_;
        }

        void RandomGeometricGraph::beginEpochWithAdditions()
        {
            ++tag_;
            // Remember as many additions as a fresh query may be worth merging (see updateNearest).
            if (recentlyAdded_.size() > std::max(kRecentlyAddedCapacity, 2u * numAlive_))
            {
                const std::size_t drop = recentlyAdded_.size() / 2u;
                oldestIncrementalTag_ = recentlyAdded_[drop].first;
                recentlyAdded_.erase(recentlyAdded_.begin(), recentlyAdded_.begin() + static_cast<long>(drop));
            }
        }

        void RandomGeometricGraph::noteAdded(StateId id)
        {
            states_[id].addedTag = tag_;
            recentlyAdded_.emplace_back(tag_, id);
        }

        void RandomGeometricGraph::rebuildNearestNeighbours()
        {
            nn_->clear();
            nnScratch_.clear();
            for (StateId id = 0u; id < states_.size(); ++id)
            {
                if (states_[id].alive)
                {
                    nnScratch_.push_back(id);
                }
            }
            nn_->add(nnScratch_);
        }

        void RandomGeometricGraph::updateConnectionParameters(double bestCost)
        {
            const double q = static_cast<double>(std::max<std::size_t>(numAlive_, 2u));
            const double n = static_cast<double>(si_->getStateDimension());
            if (useKNearest_)
            {
                const double e = std::exp(1.0);
                const auto kFor = [&](double numStates)
                { return static_cast<unsigned int>(std::ceil(radiusFactor_ * (e + e / n) * std::log(numStates))); };
                k_ = kFor(q);
                // k grows by one every time the graph grows by a factor of about 1.4 (in 7-D), and a neighbourhood
                // kept for a smaller k cannot be extended incrementally. Keeping the neighbourhoods for the k of
                // twice as many states lets them be extended until the graph has doubled.
                if (storedK_ < k_ || storedK_ > kFor(4.0 * q))
                {
                    storedK_ = kFor(2.0 * q);
                }
            }
            else
            {
                const double measure = sampler_ && sampler_->hasInformedMeasure()
                                           ? sampler_->getInformedMeasure(ompl::base::Cost(bestCost))
                                           : si_->getSpaceMeasure();
                radius_ = 2.0 * radiusFactor_ *
                          std::pow((1.0 + 1.0 / n) * (measure / ompl::unitNBallMeasure(si_->getStateDimension())) *
                                       (std::log(q) / q),
                                   1.0 / n);
            }
        }

        const std::vector<Neighbour> &RandomGeometricGraph::neighbours(StateId id)
        {
            State &state = states_[id];
            if (state.neighbourTag == tag_)
            {
                return state.neighbours;
            }
            ++numNearestNeighbourCalls_;
            updateNearest(id);
            state.neighbours.clear();
            // The kept neighbourhood may be longer than k - 1 (see updateConnectionParameters); use its head.
            const std::size_t count = useKNearest_ ? std::min<std::size_t>(state.nearest.size(), k_ > 0u ? k_ - 1u : 0u)
                                                   : state.nearest.size();
            for (std::size_t i = 0u; i < count; ++i)
            {
                const Neighbour &neighbour = state.nearest[i];
                if (state.isGoal && states_[neighbour.id].isGoal)
                {
                    continue;
                }
                const EdgeRecord *record = findEdge(id, neighbour.id);
                if (record != nullptr && record->status == EdgeStatus::Invalid)
                {
                    continue;
                }
                state.neighbours.push_back(neighbour);
            }
            if (connectStartsToGoals_ && (state.isStart || state.isGoal))
            {
                for (const StateId other : state.isStart ? goals_ : starts_)
                {
                    const EdgeRecord *record = findEdge(id, other);
                    const bool listed = std::any_of(state.neighbours.begin(), state.neighbours.end(),
                                                    [other](const Neighbour &n) { return n.id == other; });
                    if (other != id && !listed && (record == nullptr || record->status != EdgeStatus::Invalid))
                    {
                        state.neighbours.push_back(makeNeighbour(id, other));
                    }
                }
            }
            state.neighbourTag = tag_;
            return state.neighbours;
        }

        void RandomGeometricGraph::updateNearest(StateId id)
        {
            State &state = states_[id];
            const std::uint64_t since = state.neighbourTag;
            // r-disc radii change every batch, and a changed k changes every neighbourhood: query afresh.
            bool incremental = useKNearest_ && state.nearestK >= k_ && since != 0u && since >= oldestIncrementalTag_;
            if (incremental && since < lastRemovalTag_)
            {
                // States were removed since: the old neighbourhood is still exact only if all its members remain.
                for (const Neighbour &neighbour : state.nearest)
                {
                    const State &other = states_[neighbour.id];
                    if (!other.alive || other.addedTag > since)
                    {
                        incremental = false;
                        break;
                    }
                }
            }
            const auto first = std::upper_bound(recentlyAdded_.begin(), recentlyAdded_.end(), since,
                                                [](std::uint64_t tag, const std::pair<std::uint64_t, StateId> &entry)
                                                { return tag < entry.first; });
            // Merging costs one distance per added state, a fresh query what GNAT needs: a few hundred distances
            // in low dimensions, but in 7-D most of the graph (the k-nearest ball is a large part of the space), so
            // that a fixed limit made arm searches re-query nearly every neighbourhood every few batches.
            if (!incremental || static_cast<double>(recentlyAdded_.end() - first) > meanQueryCost_)
            {
                queryNearest(id);
                return;
            }
            // The m nearest of (old set - removed non-members + added) are the m nearest of (old m nearest + added).
            const std::size_t capacity = state.nearestK > 0u ? state.nearestK - 1u : 0u;
            for (auto it = first; it != recentlyAdded_.end(); ++it)
            {
                const StateId other = it->second;
                if (other == id || !states_[other].alive || states_[other].addedTag != it->first)
                {
                    continue;
                }
                const double separation = distance(id, other);
                if (state.nearest.size() >= capacity && !(separation < state.nearest.back().distance))
                {
                    continue;
                }
                const auto position = std::upper_bound(state.nearest.begin(), state.nearest.end(), separation,
                                                       [](double d, const Neighbour &n) { return d < n.distance; });
                state.nearest.insert(position, makeNeighbour(id, other, separation));
                if (state.nearest.size() > capacity)
                {
                    state.nearest.pop_back();
                }
            }
        }

        void RandomGeometricGraph::queryNearest(StateId id)
        {
            State &state = states_[id];
            nnScratch_.clear();
            if (useKNearest_)
            {
                // GNAT counts the query state itself among the k, as the reference implementation relies on.
                const std::uint64_t before = numTreeDistances_;
                nn_->nearestK(id, storedK_, nnScratch_);
                meanQueryCost_ +=
                    kQueryCostSmoothing * (static_cast<double>(numTreeDistances_ - before) - meanQueryCost_);
            }
            else
            {
                nn_->nearestR(id, radius_, nnScratch_);
            }
            state.nearest.clear();
            for (const StateId other : nnScratch_)
            {
                if (other != id)
                {
                    state.nearest.push_back(makeNeighbour(id, other, distance(id, other)));
                }
            }
            if (useKNearest_ && state.nearest.size() >= storedK_ && storedK_ > 0u)
            {
                state.nearest.resize(storedK_ - 1u);
            }
            state.nearestK = useKNearest_ ? storedK_ : 0u;
        }

        Neighbour RandomGeometricGraph::makeNeighbour(StateId from, StateId to, double distance) const
        {
            const ompl::base::State *a = states_[from].raw;
            const ompl::base::State *b = states_[to].raw;
            return Neighbour{to, distance, objective_->motionCostHeuristic(a, b).value(), segmentCount(a, b)};
        }

        Neighbour RandomGeometricGraph::makeNeighbour(StateId from, StateId to) const
        {
            return makeNeighbour(from, to, distance(from, to));
        }

        const EdgeRecord *RandomGeometricGraph::findEdge(StateId a, StateId b) const
        {
            for (const EdgeRecord &record : states_[a].edges)
            {
                if (record.neighbour == b)
                {
                    return &record;
                }
            }
            return nullptr;
        }

        EdgeRecord *RandomGeometricGraph::findEdgeMutable(StateId a, StateId b)
        {
            for (EdgeRecord &record : states_[a].edges)
            {
                if (record.neighbour == b)
                {
                    return &record;
                }
            }
            return nullptr;
        }

        EdgeRecord &RandomGeometricGraph::ensureEdge(StateId a, StateId b)
        {
            if (EdgeRecord *record = findEdgeMutable(a, b))
            {
                return *record;
            }
            states_[a].edges.push_back(EdgeRecord{b, 0u, EdgeStatus::Unknown});
            return states_[a].edges.back();
        }

        void RandomGeometricGraph::setChecksDone(StateId a, StateId b, std::uint32_t checksDone)
        {
            ensureEdge(a, b).checksDone = checksDone;
            ensureEdge(b, a).checksDone = checksDone;
        }

        void RandomGeometricGraph::markValid(StateId a, StateId b)
        {
            ensureEdge(a, b).status = EdgeStatus::Valid;
            ensureEdge(b, a).status = EdgeStatus::Valid;
        }

        void RandomGeometricGraph::markInvalid(StateId a, StateId b)
        {
            ensureEdge(a, b).status = EdgeStatus::Invalid;
            ensureEdge(b, a).status = EdgeStatus::Invalid;
            const auto drop = [](std::vector<Neighbour> &list, StateId id) {
                list.erase(std::remove_if(list.begin(), list.end(), [id](const Neighbour &n) { return n.id == id; }),
                           list.end());
            };
            drop(states_[a].neighbours, b);
            drop(states_[b].neighbours, a);
        }

        Effort RandomGeometricGraph::edgeEffort(StateId a, StateId b, std::uint32_t segments) const
        {
            const EdgeRecord *record = findEdge(a, b);
            if (record == nullptr)
            {
                return segments;
            }
            if (record->status == EdgeStatus::Valid)
            {
                return 0u;
            }
            return segments > record->checksDone ? segments - record->checksDone : 0u;
        }
    }  // namespace informed
}  // namespace gitstar
