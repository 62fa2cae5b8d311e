// The reverse search of Engine: an edge-queue search from the goals towards the starts over the RGG, with sparse
// collision checks. It computes the heuristics ĥ, h̃ and ē that order the forward search.
#include <algorithm>

#include "gitstar/planner/informed/Engine.h"

namespace gitstar
{
    namespace informed
    {
        namespace
        {
            double effortAsDouble(Effort effort)
            {
                return effort == kUnknownEffort ? kInfiniteCost : static_cast<double>(effort);
            }
        }  // namespace

        bool Engine::continueReverseSearch() const
        {
            if (reverseQueue_.empty())
            {
                return false;
            }
            // The reverse search only orders forward-queue edges, and nothing refills an empty forward queue before
            // the next batch, which starts the reverse search over. The reference EIT* searches on to exhaustion
            // here; when the starts cannot reach the graph yet (a start in an enclosure, all its edges invalid),
            // that repeats a search over the whole graph every batch for nothing, and batches get slower and
            // slower (kitchen: 88 batches in 10 s, 9e3 states, no solution).
            if (forwardQueue_.empty())
            {
                return false;
            }
            const State &frontTarget =
                graph_->state(forwardQueue_.element(forwardQueue_.front(inflation_)).edge.target);
            // The forward front is settled and nothing the reverse search could still find is cheaper.
            if (frontTarget.reverse.closed && forwardQueue_.minLowerBound() < reverseQueue_.minAdmissibleCost())
            {
                return false;
            }
            // Every forward target is settled already.
            if (openTargets_ == 0u)
            {
                return false;
            }
            // Before the first solution, any connection to the reverse tree is worth following at once.
            if (std::isinf(inflation_) && frontTarget.reverse.inTree)
            {
                return false;
            }
            return true;
        }

        void Engine::iterateReverseSearch()
        {
            const ReverseQueueElement element = reverseQueue_.pop();
            const StateId source = element.edge.source;
            const StateId target = element.edge.target;
            closeState(source);

            State &targetState = graph_->state(target);
            if (targetState.reverse.inTree && targetState.reverse.parent == source)
            {
                expandReverse(target, source);
                return;
            }
            if (bestCost_ < kInfiniteCost && !(element.admissibleCost < bestCost_))
            {
                return;
            }
            const State &sourceState = graph_->state(source);
            const double costToGo = sourceState.reverse.admissibleCostToGo + element.costHeuristic;
            // Test the cheap condition before spending collision checks on an edge that could not help.
            if (!(costToGo < targetState.reverse.admissibleCostToGo))
            {
                return;
            }
            const EdgeCheckResult result = checkEdge(source, target, element.segments, sparseChecks_);
            if (result == EdgeCheckResult::Interrupted)
            {
                reverseQueue_.insert(element);
                return;
            }
            if (result == EdgeCheckResult::Invalid)
            {
                return;
            }
            setReverseParent(target, source);
            // Re-fetch: nothing above adds states, but keep the references obviously fresh.
            State &child = graph_->state(target);
            const State &parent = graph_->state(source);
            child.reverse.admissibleCostToGo = costToGo;
            child.reverse.estimatedCostToGo =
                std::min(child.reverse.estimatedCostToGo, parent.reverse.estimatedCostToGo + element.costHeuristic);
            child.reverse.effortToGo =
                std::min(child.reverse.effortToGo,
                         addEfforts(parent.reverse.effortToGo, graph_->edgeEffort(source, target, element.segments)));
            for (const ForwardQueue::Handle handle : forwardQueue_.incoming(target))
            {
                rekeyForward(handle);
            }
            expandReverse(target, source);
        }

        void Engine::expandReverse(StateId id, StateId skip)
        {
            const std::vector<Neighbour> &neighbours = expand(id);
            if (features_)
            {
                expansionIds_.clear();
                for (const Neighbour &neighbour : neighbours)
                {
                    expansionIds_.push_back(neighbour.id);
                }
                features_->onReverseExpansion(id, expansionIds_.data(), expansionIds_.size());
            }
            const State &state = graph_->state(id);
            ReverseEdgeTerms terms;
            ReverseKeyValue key{{0.0, 0.0, 0.0}};
            bool inserted = false;
            for (const Neighbour &neighbour : neighbours)
            {
                if (neighbour.id == skip)
                {
                    continue;
                }
                const State &other = graph_->state(neighbour.id);
                // Goals already have a cost-to-go of zero; no edge can improve it.
                if (other.isGoal)
                {
                    continue;
                }
                if (!(state.reverse.admissibleCostToGo + neighbour.costHeuristic < other.reverse.admissibleCostToGo))
                {
                    continue;
                }
                fillTerms(id, neighbour.id, neighbour, terms);
                const double admissibleCost = terms.admissibleCost();
                if (bestCost_ < kInfiniteCost && !(admissibleCost < bestCost_))
                {
                    continue;
                }
                key_->compute(terms, key);
                const Edge edge{id, neighbour.id};
                const ReverseQueue::Handle handle = reverseQueue_.find(edge);
                if (handle == ReverseQueue::kNone)
                {
                    reverseQueue_.insert(
                        ReverseQueueElement{edge, key, admissibleCost, neighbour.costHeuristic, neighbour.segments});
                }
                else
                {
                    reverseQueue_.update(handle, key, admissibleCost);
                }
                inserted = true;
            }
            if (!inserted)
            {
                closeState(id);
            }
        }

        void Engine::fillTerms(StateId source, StateId target, const Neighbour &edge, ReverseEdgeTerms &terms) const
        {
            const State &s = graph_->state(source);
            const State &t = graph_->state(target);
            terms.sourceCostToCome = s.costToComeLowerBound;
            terms.targetCostToCome = t.costToComeLowerBound;
            terms.sourceCostToGo = s.reverse.admissibleCostToGo;
            terms.targetCostToGo = t.reverse.admissibleCostToGo;
            terms.edgeCost = edge.costHeuristic;
            terms.sourceEffortToGo = effortAsDouble(s.reverse.effortToGo);
            terms.edgeEffort = effortAsDouble(graph_->edgeEffort(source, target, edge.segments));
            terms.targetEffortToCome = effortAsDouble(t.effortToComeLowerBound);
            if (needsPotential_)
            {
                terms.sourcePotential = features_->potential(source);
                terms.targetPotential = features_->potential(target);
            }
            if (needsImportance_)
            {
                terms.targetImportance = features_->importance(target);
            }
            terms.dimension = static_cast<double>(si_->getStateDimension());
            terms.numSamples = static_cast<double>(graph_->numStates());
        }

        void Engine::restartReverseSearch(bool rootAtGoals)
        {
            reverseQueue_.clear();
            for (const StateId id : reverseTreeStates_)
            {
                ReverseVertex &vertex = graph_->state(id).reverse;
                vertex.inTree = false;
                vertex.closed = false;
                vertex.admissibleCostToGo = kInfiniteCost;
                vertex.estimatedCostToGo = kInfiniteCost;
                vertex.effortToGo = kUnknownEffort;
                vertex.parent = kNoState;
                vertex.children.clear();
            }
            reverseTreeStates_.clear();
            openTargets_ = forwardQueue_.size();
            if (!rootAtGoals)
            {
                return;
            }
            statistics_.reverseRestarts.increment();
            for (const StateId goal : graph_->goals())
            {
                State &state = graph_->state(goal);
                if (!state.alive || state.costToComeLowerBound > bestCost_)
                {
                    continue;
                }
                state.reverse.inTree = true;
                state.reverse.admissibleCostToGo = 0.0;
                state.reverse.estimatedCostToGo = 0.0;
                state.reverse.effortToGo = 0u;
                reverseTreeStates_.push_back(goal);
            }
            // Expand after rooting all goals; expandReverse skips goal targets.
            const std::size_t numRoots = reverseTreeStates_.size();
            for (std::size_t i = 0u; i < numRoots; ++i)
            {
                expandReverse(reverseTreeStates_[i], kNoState);
            }
        }

        void Engine::setReverseParent(StateId child, StateId parent)
        {
            ReverseVertex &vertex = graph_->state(child).reverse;
            if (vertex.inTree)
            {
                if (vertex.parent != kNoState)
                {
                    auto &siblings = graph_->state(vertex.parent).reverse.children;
                    const auto it = std::find(siblings.begin(), siblings.end(), child);
                    if (it != siblings.end())
                    {
                        *it = siblings.back();
                        siblings.pop_back();
                    }
                }
            }
            else
            {
                vertex.inTree = true;
                reverseTreeStates_.push_back(child);
            }
            vertex.parent = parent;
            graph_->state(parent).reverse.children.push_back(child);
        }

        void Engine::closeState(StateId id)
        {
            ReverseVertex &vertex = graph_->state(id).reverse;
            if (!vertex.closed)
            {
                vertex.closed = true;
                openTargets_ -= forwardQueue_.incoming(id).size();
            }
        }
    }  // namespace informed
}  // namespace gitstar
