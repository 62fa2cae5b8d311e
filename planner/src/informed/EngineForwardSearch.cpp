// The forward search of Engine: grows the solution tree from the starts, fully checking every edge it adds,
// selecting edges by EIT*'s ε rule over the reverse search's heuristics.
#include <algorithm>
#include <limits>

#include <ompl/base/OptimizationObjective.h>

#include "gitstar/planner/informed/Engine.h"

namespace gitstar
{
    namespace informed
    {
        bool Engine::continueForwardSearch() const
        {
            return !forwardQueue_.empty() && bestCost_ > truncation_ * forwardQueue_.minLowerBound();
        }

        void Engine::iterateForwardSearch()
        {
            const ForwardQueue::Handle handle = forwardQueue_.front(inflation_);
            const ForwardQueueElement element = forwardQueue_.element(handle);
            removeForward(handle);
            const StateId source = element.edge.source;
            const StateId target = element.edge.target;
            const State &sourceState = graph_->state(source);
            const State &targetState = graph_->state(target);

            if (targetState.forward.parent == source)
            {
                // A tree edge from an earlier batch: already checked, just continue from its target.
                if (!targetState.isGoal)
                {
                    expandForward(target);
                }
                return;
            }
            const double costToComeBound = sourceState.forward.costToCome + element.costHeuristic;
            // Both tests use only admissible quantities, so an edge failing them could not pass after a full check.
            if (!(costToComeBound < targetState.forward.costToCome) ||
                !(costToComeBound + targetState.reverse.admissibleCostToGo < bestCost_))
            {
                return;
            }

            const EdgeCheckResult result =
                checkEdge(source, target, element.segments, std::numeric_limits<std::uint32_t>::max());
            if (result == EdgeCheckResult::Interrupted)
            {
                forwardQueue_.insert(element);
                if (!graph_->state(target).reverse.closed)
                {
                    ++openTargets_;
                }
                return;
            }
            if (result == EdgeCheckResult::Invalid)
            {
                const State &s = graph_->state(source);
                const State &t = graph_->state(target);
                const bool reverseTreeEdge = (t.reverse.inTree && t.reverse.parent == source) ||
                                             (s.reverse.inTree && s.reverse.parent == target);
                if (reverseTreeEdge)
                {
                    // The heuristics were built on an edge that does not exist: look closer and rebuild them.
                    const std::uint64_t raised = 2u * static_cast<std::uint64_t>(sparseChecks_) + 1u;
                    sparseChecks_ = static_cast<unsigned int>(
                        std::min<std::uint64_t>(raised, std::numeric_limits<std::uint32_t>::max()));
                    restartReverseSearch(true);
                    rekeyAllForward();
                }
                return;
            }

            const double edgeCost =
                objective_->motionCost(graph_->state(source).raw, graph_->state(target).raw).value();
            const double costToCome = graph_->state(source).forward.costToCome + edgeCost;
            const State &updated = graph_->state(target);
            if (!(costToCome < updated.forward.costToCome) ||
                !(costToCome + updated.reverse.admissibleCostToGo < bestCost_))
            {
                return;
            }
            setForwardParent(target, source, edgeCost);
            propagateCostToCome(target);
            for (const ForwardQueue::Handle outgoing : forwardQueue_.outgoing(target))
            {
                rekeyForward(outgoing);
            }
            if (graph_->state(target).isGoal)
            {
                updateExactSolution(target);
            }
            else
            {
                expandForward(target);
            }
        }

        void Engine::expandForward(StateId id)
        {
            const std::vector<Neighbour> &neighbours = expand(id);
            const State &state = graph_->state(id);
            for (const Neighbour &neighbour : neighbours)
            {
                if (neighbour.id == state.forward.parent)
                {
                    continue;
                }
                const State &other = graph_->state(neighbour.id);
                if (other.isStart)
                {
                    continue;
                }
                const bool treeEdge = other.forward.parent == id;
                if (!treeEdge && !(state.forward.costToCome + neighbour.costHeuristic < other.forward.costToCome))
                {
                    continue;
                }
                insertOrUpdateForward(id, neighbour);
            }
        }

        void Engine::insertOrUpdateForward(StateId source, const Neighbour &edge)
        {
            const double costToCome = graph_->state(source).forward.costToCome;
            const State &target = graph_->state(edge.id);
            const double lowerBound = costToCome + edge.costHeuristic + target.reverse.admissibleCostToGo;
            const double estimate = costToCome + edge.costHeuristic + target.reverse.estimatedCostToGo;
            const Effort effort =
                addEfforts(graph_->edgeEffort(source, edge.id, edge.segments), target.reverse.effortToGo);
            const ForwardQueue::Handle handle = forwardQueue_.find(Edge{source, edge.id});
            if (handle != ForwardQueue::kNone)
            {
                forwardQueue_.update(handle, lowerBound, estimate, effort);
                return;
            }
            ForwardQueueElement element;
            element.edge = Edge{source, edge.id};
            element.costHeuristic = edge.costHeuristic;
            element.costEstimate = edge.costHeuristic;
            element.segments = edge.segments;
            element.lowerBound = lowerBound;
            element.estimate = estimate;
            element.effort = effort;
            forwardQueue_.insert(element);
            if (!target.reverse.closed)
            {
                ++openTargets_;
            }
        }

        void Engine::removeForward(ForwardQueue::Handle handle)
        {
            if (!graph_->state(forwardQueue_.element(handle).edge.target).reverse.closed)
            {
                --openTargets_;
            }
            forwardQueue_.remove(handle);
        }

        void Engine::rekeyForward(ForwardQueue::Handle handle)
        {
            const ForwardQueueElement &element = forwardQueue_.element(handle);
            const double costToCome = graph_->state(element.edge.source).forward.costToCome;
            const State &target = graph_->state(element.edge.target);
            forwardQueue_.update(
                handle, costToCome + element.costHeuristic + target.reverse.admissibleCostToGo,
                costToCome + element.costEstimate + target.reverse.estimatedCostToGo,
                addEfforts(graph_->edgeEffort(element.edge.source, element.edge.target, element.segments),
                           target.reverse.effortToGo));
        }

        void Engine::rekeyAllForward()
        {
            // Updating reorders the heap arrays, so iterate over a copy of the handles.
            handles_.assign(forwardQueue_.handles().begin(), forwardQueue_.handles().end());
            for (const ForwardQueue::Handle handle : handles_)
            {
                rekeyForward(handle);
            }
        }

        void Engine::setForwardParent(StateId child, StateId parent, double edgeCost)
        {
            ForwardVertex &vertex = graph_->state(child).forward;
            if (vertex.parent != kNoState)
            {
                auto &siblings = graph_->state(vertex.parent).forward.children;
                const auto it = std::find(siblings.begin(), siblings.end(), child);
                if (it != siblings.end())
                {
                    *it = siblings.back();
                    siblings.pop_back();
                }
            }
            vertex.parent = parent;
            vertex.edgeCost = edgeCost;
            vertex.costToCome = graph_->state(parent).forward.costToCome + edgeCost;
            graph_->state(parent).forward.children.push_back(child);
        }

        void Engine::propagateCostToCome(StateId root)
        {
            stack_.assign(graph_->state(root).forward.children.begin(), graph_->state(root).forward.children.end());
            while (!stack_.empty())
            {
                const StateId id = stack_.back();
                stack_.pop_back();
                State &state = graph_->state(id);
                state.forward.costToCome =
                    graph_->state(state.forward.parent).forward.costToCome + state.forward.edgeCost;
                for (const ForwardQueue::Handle handle : forwardQueue_.outgoing(id))
                {
                    rekeyForward(handle);
                }
                if (state.isGoal)
                {
                    updateExactSolution(id);
                }
                stack_.insert(stack_.end(), state.forward.children.begin(), state.forward.children.end());
            }
        }

        void Engine::detachForwardSubtree(StateId root)
        {
            State &state = graph_->state(root);
            if (state.forward.parent == kNoState && !(state.forward.costToCome < kInfiniteCost))
            {
                return;
            }
            if (state.forward.parent != kNoState)
            {
                auto &siblings = graph_->state(state.forward.parent).forward.children;
                const auto it = std::find(siblings.begin(), siblings.end(), root);
                if (it != siblings.end())
                {
                    *it = siblings.back();
                    siblings.pop_back();
                }
            }
            stack_.clear();
            stack_.push_back(root);
            while (!stack_.empty())
            {
                const StateId id = stack_.back();
                stack_.pop_back();
                ForwardVertex &vertex = graph_->state(id).forward;
                if (!graph_->state(id).isStart)
                {
                    vertex.costToCome = kInfiniteCost;
                }
                vertex.parent = kNoState;
                stack_.insert(stack_.end(), vertex.children.begin(), vertex.children.end());
                vertex.children.clear();
            }
        }
    }  // namespace informed
}  // namespace gitstar
