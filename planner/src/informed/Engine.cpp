#include "gitstar/planner/informed/Engine.h"

#include <algorithm>
#include <cmath>

#include <ompl/base/Goal.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/util/Console.h>

namespace gitstar
{
    namespace informed
    {
        Engine::Engine(const ompl::base::Planner &owner, ReverseKeyPtr key, ForwardPolicyPtr policy,
                       SearchFeaturesPtr features)
            : owner_(owner),
              key_(std::move(key)),
              policy_(std::move(policy)),
              features_(std::move(features)),
              si_(owner.getSpaceInformation()),
              graph_(std::make_unique<RandomGeometricGraph>(si_, features_.get())),
              checker_(std::make_unique<SparseCollisionChecker>(si_)),
              reverseQueue_(key_->numComponents(), key_->leadsWithAdmissibleCost()),
              needsPotential_(key_->needsPotential() && features_ != nullptr),
              needsImportance_(key_->needsImportance() && features_ != nullptr)
        {
        }

        Engine::~Engine() = default;

        void Engine::clear()
        {
            forwardQueue_.clear();
            reverseQueue_.clear();
            graph_->clear();
            reverseTreeStates_.clear();
            inputStates_.reset();
            pdef_.reset();
            objective_.reset();
            bestCost_ = kInfiniteCost;
            bestGoal_ = kNoState;
            objectiveSatisfied_ = false;
            approximateDistance_ = kInfiniteCost;
            sparseChecks_ = parameters_.initialNumSparseCollisionChecks;
            openTargets_ = 0u;
            statistics_.reset();
            checkerBaseline_ = checker_->numStateChecks();
            if (features_)
            {
                features_->onClear();
            }
            updatePolicyFactors();
        }

        void Engine::ensureProblem()
        {
            const ompl::base::ProblemDefinitionPtr &pdef = owner_.getProblemDefinition();
            if (pdef == pdef_ && inputStates_)
            {
                return;
            }
            clear();
            pdef_ = pdef;
            if (!pdef_->hasOptimizationObjective())
            {
                pdef_->setOptimizationObjective(std::make_shared<ompl::base::PathLengthOptimizationObjective>(si_));
            }
            objective_ = pdef_->getOptimizationObjective();
            graph_->setSeed(parameters_.seed);
            graph_->setProblem(pdef_);
            graph_->setRadiusFactor(parameters_.radiusFactor);
            graph_->setUseKNearest(parameters_.useKNearest);
            inputStates_ = std::make_unique<ompl::base::PlannerInputStates>(&owner_);
            goalsFromInput_ = 0u;
        }

        bool Engine::updateStartsAndGoals(const ompl::base::PlannerTerminationCondition &ptc, bool waitForGoal)
        {
            bool changed = false;
            while (inputStates_->haveMoreStartStates())
            {
                if (const ompl::base::State *start = inputStates_->nextStart())
                {
                    const StateId id = graph_->addStart(start);
                    graph_->state(id).forward.costToCome = 0.0;
                    changed = true;
                }
            }
            if (goalsFromInput_ == 0u && waitForGoal)
            {
                if (const ompl::base::State *goal = inputStates_->nextGoal(ptc))
                {
                    graph_->addGoal(goal);
                    ++goalsFromInput_;
                    changed = true;
                }
            }
            while (goalsFromInput_ < parameters_.maxNumGoals && inputStates_->haveMoreGoalStates())
            {
                const ompl::base::State *goal = inputStates_->nextGoal();
                if (goal == nullptr)
                {
                    break;
                }
                graph_->addGoal(goal);
                ++goalsFromInput_;
                changed = true;
            }
            if (changed)
            {
                graph_->startsOrGoalsChanged();
            }
            return changed;
        }

        ompl::base::PlannerStatus Engine::solve(const ompl::base::PlannerTerminationCondition &ptc)
        {
            ensureProblem();
            graph_->setRadiusFactor(parameters_.radiusFactor);
            graph_->setUseKNearest(parameters_.useKNearest);
            graph_->setConnectStartsToGoals(parameters_.connectStartsToGoals);
            ptc_ = &ptc;
            updateStartsAndGoals(ptc, true);
            if (graph_->starts().empty())
            {
                OMPL_WARN("%s: no valid start state.", owner_.getName().c_str());
                ptc_ = nullptr;
                return ompl::base::PlannerStatus::INVALID_START;
            }
            if (graph_->goals().empty())
            {
                OMPL_WARN("%s: no valid goal state.", owner_.getName().c_str());
                ptc_ = nullptr;
                return ptc() ? ompl::base::PlannerStatus::TIMEOUT : ompl::base::PlannerStatus::INVALID_GOAL;
            }

            while (!ptc() && continueSolving())
            {
                iterate();
            }

            // The user may have cleared the solutions between calls; the best one is still ours.
            if (bestGoal_ != kNoState && !pdef_->hasExactSolution())
            {
                ompl::base::PlannerSolution solution(pathTo(bestGoal_));
                solution.setPlannerName(owner_.getName());
                solution.setOptimized(objective_, ompl::base::Cost(bestCost_), objectiveSatisfied_);
                pdef_->addSolutionPath(solution);
            }
            ptc_ = nullptr;
            if (bestGoal_ != kNoState)
            {
                return ompl::base::PlannerStatus::EXACT_SOLUTION;
            }
            if (parameters_.trackApproximateSolutions)
            {
                reportApproximateSolution();
                if (approximateDistance_ < kInfiniteCost)
                {
                    return ompl::base::PlannerStatus::APPROXIMATE_SOLUTION;
                }
            }
            return ompl::base::PlannerStatus::TIMEOUT;
        }

        bool Engine::continueSolving() const
        {
            if (objectiveSatisfied_)
            {
                return false;
            }
            // Nothing can beat the straight line between a start and a goal, unless more of them may arrive.
            return !(bestCost_ <= graph_->minPossibleCost() && !inputStates_->haveMoreStartStates() &&
                     !inputStates_->haveMoreGoalStates());
        }

        void Engine::iterate()
        {
            statistics_.iterations.increment();
            if (continueReverseSearch())
            {
                iterateReverseSearch();
            }
            else if (continueForwardSearch())
            {
                iterateForwardSearch();
            }
            else
            {
                improveApproximation();
            }
        }

        void Engine::improveApproximation()
        {
            updateStartsAndGoals(*ptc_, false);
            // The reverse search ran out of edges without a solution: the sparse graph does not connect the goals
            // to the forward tree, and proving that took a search over every state the goals reach. The batch
            // then grows with the graph, so that such proofs are repeated after each quarter more states rather
            // than after every fixed batch (which, in 7-D clutter, made that search the bulk of the work).
            // Its inputs do not change while a batch is drawn (unless a goal arrives), so an interrupted batch
            // resumes with the same size.
            const bool provedDisconnected = bestGoal_ == kNoState && reverseQueue_.empty();
            const std::size_t batchSize = provedDisconnected
                                              ? std::max<std::size_t>(parameters_.batchSize, graph_->numStates() / 4u)
                                              : parameters_.batchSize;
            const bool complete = graph_->sampleBatch(batchSize, bestCost_, parameters_.usePruning, *ptc_);
            statistics_.sampledStateChecks.set(graph_->numSampledStates());
            if (!complete)
            {
                return;
            }
            // Both searches start over on the new graph; the forward tree is kept and re-traversed for free.
            forwardQueue_.clear();
            openTargets_ = 0u;
            restartReverseSearch(false);
            if (parameters_.usePruning && bestCost_ < kInfiniteCost)
            {
                pruneGraph();
            }
            graph_->addPendingSamples(bestCost_);
            statistics_.batches.increment();
            updatePolicyFactors();
            sparseChecks_ = std::max(1u, parameters_.initialNumSparseCollisionChecks);
            restartReverseSearch(true);
            for (const StateId start : graph_->starts())
            {
                expandForward(start);
            }
            statistics_.nearestNeighbourCalls.set(graph_->numNearestNeighbourCalls());
        }

        void Engine::pruneGraph()
        {
            graph_->collectPrunable(bestCost_, prunable_);
            for (const StateId id : prunable_)
            {
                detachForwardSubtree(id);
            }
            graph_->removeStates(prunable_);
        }

        void Engine::updatePolicyFactors()
        {
            ForwardPolicyInputs inputs;
            inputs.dimension = si_->getStateDimension();
            inputs.numSamples = graph_->numStates();
            inputs.hasSolution = bestGoal_ != kNoState;
            inflation_ = policy_->inflationFactor(inputs);
            truncation_ = policy_->truncationFactor(inputs);
        }

        std::shared_ptr<ompl::geometric::PathGeometric> Engine::pathTo(StateId state) const
        {
            std::vector<StateId> branch;
            for (StateId id = state; id != kNoState; id = graph_->state(id).forward.parent)
            {
                branch.push_back(id);
            }
            auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
            for (auto it = branch.rbegin(); it != branch.rend(); ++it)
            {
                path->append(graph_->state(*it).raw);
            }
            return path;
        }

        void Engine::updateExactSolution(StateId goal)
        {
            const double cost = graph_->state(goal).forward.costToCome;
            if (!(cost < bestCost_))
            {
                return;
            }
            bestCost_ = cost;
            bestGoal_ = goal;
            statistics_.bestCost.store(cost, std::memory_order_relaxed);
            objectiveSatisfied_ = objective_->isSatisfied(ompl::base::Cost(cost));
            updatePolicyFactors();

            const auto path = pathTo(goal);
            ompl::base::PlannerSolution solution(path);
            solution.setPlannerName(owner_.getName());
            solution.setOptimized(objective_, ompl::base::Cost(cost), objectiveSatisfied_);
            pdef_->addSolutionPath(solution);

            if (const auto &callback = pdef_->getIntermediateSolutionCallback())
            {
                std::vector<const ompl::base::State *> states(path->getStates().begin(), path->getStates().end());
                callback(&owner_, states, ompl::base::Cost(cost));
            }
            OMPL_DEBUG("%s: solution of cost %.6f after %zu states.", owner_.getName().c_str(), cost,
                       graph_->numStates());
        }

        void Engine::reportApproximateSolution()
        {
            const ompl::base::GoalPtr &goal = pdef_->getGoal();
            StateId closest = kNoState;
            double closestDistance = kInfiniteCost;
            for (StateId id = 0u; id < graph_->idBound(); ++id)
            {
                const State &state = graph_->state(id);
                if (!state.alive || !(state.forward.costToCome < kInfiniteCost))
                {
                    continue;
                }
                double distance = kInfiniteCost;
                goal->isSatisfied(state.raw, &distance);
                if (distance < closestDistance)
                {
                    closestDistance = distance;
                    closest = id;
                }
            }
            if (closest == kNoState || !(closestDistance < approximateDistance_))
            {
                return;
            }
            approximateDistance_ = closestDistance;
            ompl::base::PlannerSolution solution(pathTo(closest));
            solution.setPlannerName(owner_.getName());
            solution.setApproximate(closestDistance);
            solution.setOptimized(objective_, ompl::base::Cost(graph_->state(closest).forward.costToCome), false);
            pdef_->addSolutionPath(solution);
        }

        const std::vector<Neighbour> &Engine::expand(StateId id)
        {
            if (++stamp_ == 0u)
            {
                // The stamp wrapped: forget every old stamp so that none can collide with the new ones.
                for (StateId other = 0u; other < graph_->idBound(); ++other)
                {
                    graph_->state(other).stamp = 0u;
                }
                stamp_ = 1u;
            }
            expansion_.clear();
            for (const Neighbour &neighbour : graph_->neighbours(id))
            {
                expansion_.push_back(neighbour);
                graph_->state(neighbour.id).stamp = stamp_;
            }
            State &state = graph_->state(id);
            state.stamp = stamp_;
            // Tree edges stay expandable even when the current neighbourhood no longer contains them.
            const auto addTreeNeighbour = [&](StateId other)
            {
                if (other == kNoState || graph_->state(other).stamp == stamp_)
                {
                    return;
                }
                graph_->state(other).stamp = stamp_;
                const EdgeRecord *record = graph_->findEdge(id, other);
                if (record == nullptr || record->status != EdgeStatus::Invalid)
                {
                    expansion_.push_back(graph_->makeNeighbour(id, other));
                }
            };
            addTreeNeighbour(state.forward.parent);
            for (const StateId child : state.forward.children)
            {
                addTreeNeighbour(child);
            }
            if (state.reverse.inTree)
            {
                addTreeNeighbour(state.reverse.parent);
                for (const StateId child : state.reverse.children)
                {
                    addTreeNeighbour(child);
                }
            }
            return expansion_;
        }

        EdgeCheckResult Engine::checkEdge(StateId source, StateId target, std::uint32_t segments, std::uint32_t checks)
        {
            std::uint32_t done = 0u;
            if (const EdgeRecord *record = graph_->findEdge(source, target))
            {
                if (record->status == EdgeStatus::Valid)
                {
                    return EdgeCheckResult::Valid;
                }
                if (record->status == EdgeStatus::Invalid)
                {
                    return EdgeCheckResult::Invalid;
                }
                done = record->checksDone;
            }
            const std::uint32_t interior = segments > 1u ? segments - 1u : 0u;
            if (done < std::min(checks, interior))
            {
                // The edge's check count is shared by both directions, so positions are always counted from the
                // state with the smaller id: the forward search then skips exactly what the reverse search checked.
                const StateId from = std::min(source, target);
                const StateId to = std::max(source, target);
                const EdgeCheckResult result =
                    checker_->check(graph_->state(from).raw, graph_->state(to).raw, segments, done, checks, ptc_);
                statistics_.edgeStateChecks.set(checker_->numStateChecks() - checkerBaseline_);
                graph_->setChecksDone(source, target, done);
                if (result == EdgeCheckResult::Invalid)
                {
                    graph_->markInvalid(source, target);
                    return result;
                }
                if (result == EdgeCheckResult::Interrupted)
                {
                    return result;
                }
            }
            if (done >= interior)
            {
                graph_->markValid(source, target);
                statistics_.fullyCheckedEdges.increment();
            }
            return EdgeCheckResult::Valid;
        }

        void Engine::getPlannerData(ompl::base::PlannerData &data) const
        {
            if (!pdef_)
            {
                return;
            }
            for (StateId id = 0u; id < graph_->idBound(); ++id)
            {
                const State &state = graph_->state(id);
                if (!state.alive)
                {
                    continue;
                }
                if (state.isStart)
                {
                    data.addStartVertex(ompl::base::PlannerDataVertex(state.raw, static_cast<int>(id)));
                }
                else if (state.isGoal)
                {
                    data.addGoalVertex(ompl::base::PlannerDataVertex(state.raw, static_cast<int>(id)));
                }
                else if (state.forward.costToCome < kInfiniteCost)
                {
                    data.addVertex(ompl::base::PlannerDataVertex(state.raw, static_cast<int>(id)));
                }
            }
            for (StateId id = 0u; id < graph_->idBound(); ++id)
            {
                const State &state = graph_->state(id);
                if (state.alive && state.forward.parent != kNoState)
                {
                    const State &parent = graph_->state(state.forward.parent);
                    data.addEdge(ompl::base::PlannerDataVertex(parent.raw, static_cast<int>(state.forward.parent)),
                                 ompl::base::PlannerDataVertex(state.raw, static_cast<int>(id)),
                                 ompl::base::PlannerDataEdge(), ompl::base::Cost(state.forward.edgeCost));
                }
            }
        }
    }  // namespace informed
}  // namespace gitstar
