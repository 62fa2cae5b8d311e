#include "gitstar/server/PlanRunner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <spdlog/spdlog.h>

#include "gitstar/planner/bench/PlannerFactory.h"
#include "gitstar/planner/informed/GuidedPathLengthObjective.h"
#include "gitstar/planner/informed/GuidedStateSampler.h"
#include "gitstar/planner/scene/LinearMotionGuide.h"
#include "gitstar/server/Validation.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace gitstar
{
    namespace server
    {
        namespace
        {
            using Waypoints = std::vector<std::vector<double>>;

            std::int64_t unixNanos()
            {
                return std::chrono::duration_cast<std::chrono::nanoseconds>(
                           std::chrono::system_clock::now().time_since_epoch())
                    .count();
            }

            double secondsBetween(SteadyClock::time_point from, SteadyClock::time_point to)
            {
                return std::chrono::duration<double>(to - from).count();
            }

            /** Counts validity checks for the statistics and the collision-check metric; delegates the rest. */
            class CountingValidityChecker : public ob::StateValidityChecker
            {
            public:
                CountingValidityChecker(const ob::SpaceInformationPtr &si, ob::StateValidityCheckerPtr inner,
                                        std::shared_ptr<std::atomic<std::uint64_t>> count)
                    : StateValidityChecker(si), inner_(std::move(inner)), count_(std::move(count))
                {
                    specs_ = inner_->getSpecs();
                }

                bool isValid(const ob::State *state) const override
                {
                    count_->fetch_add(1, std::memory_order_relaxed);
                    return inner_->isValid(state);
                }

                bool isValid(const ob::State *state, double &dist) const override
                {
                    count_->fetch_add(1, std::memory_order_relaxed);
                    return inner_->isValid(state, dist);
                }

                double clearance(const ob::State *state) const override { return inner_->clearance(state); }

            private:
                ob::StateValidityCheckerPtr inner_;
                std::shared_ptr<std::atomic<std::uint64_t>> count_;
            };

            /** Counts the samples drawn through the space's sampler allocator. */
            class CountingSampler : public ob::StateSampler
            {
            public:
                CountingSampler(const ob::StateSpace *space, ob::StateSamplerPtr inner,
                                std::shared_ptr<std::atomic<std::uint64_t>> count)
                    : StateSampler(space), inner_(std::move(inner)), count_(std::move(count))
                {
                }

                void sampleUniform(ob::State *state) override
                {
                    count_->fetch_add(1, std::memory_order_relaxed);
                    inner_->sampleUniform(state);
                }

                void sampleUniformNear(ob::State *state, const ob::State *near, double distance) override
                {
                    count_->fetch_add(1, std::memory_order_relaxed);
                    inner_->sampleUniformNear(state, near, distance);
                }

                void sampleGaussian(ob::State *state, const ob::State *mean, double stdDev) override
                {
                    count_->fetch_add(1, std::memory_order_relaxed);
                    inner_->sampleGaussian(state, mean, stdDev);
                }

            private:
                ob::StateSamplerPtr inner_;
                std::shared_ptr<std::atomic<std::uint64_t>> count_;
            };

            /** Any of several joint-space balls. Sampling returns the centres in turn (so informed samplers see
                a countable goal set) and, for balls with room, states drawn near them. */
            class AnyOfJointGoals : public ob::GoalSampleableRegion
            {
            public:
                AnyOfJointGoals(const ob::SpaceInformationPtr &si, const std::vector<GoalSpec> &goals)
                    : GoalSampleableRegion(si), sampler_(si->allocStateSampler())
                {
                    for (const GoalSpec &goal : goals)
                    {
                        auto *state = si->allocState();
                        si->getStateSpace()->copyFromReals(state, goal.center);
                        centers_.push_back(state);
                        tolerances_.push_back(goal.tolerance);
                    }
                    setThreshold(1e-9);
                }

                ~AnyOfJointGoals() override
                {
                    for (auto *state : centers_)
                    {
                        si_->freeState(state);
                    }
                }

                double distanceGoal(const ob::State *state) const override
                {
                    double best = std::numeric_limits<double>::infinity();
                    for (std::size_t i = 0; i < centers_.size(); ++i)
                    {
                        best = std::min(best, std::max(0.0, si_->distance(state, centers_[i]) - tolerances_[i]));
                    }
                    return best;
                }

                void sampleGoal(ob::State *state) const override
                {
                    const std::size_t i = next_++ % centers_.size();
                    // Centres first, then, for regions, states near them that are inside the ball.
                    if (tolerances_[i] > 0.0 && next_ > centers_.size())
                    {
                        for (int attempt = 0; attempt < 10; ++attempt)
                        {
                            sampler_->sampleUniformNear(state, centers_[i], tolerances_[i]);
                            if (si_->distance(state, centers_[i]) <= tolerances_[i])
                            {
                                return;
                            }
                        }
                    }
                    si_->copyState(state, centers_[i]);
                }

                unsigned int maxSampleCount() const override
                {
                    const bool anyRegion = std::any_of(tolerances_.begin(), tolerances_.end(),
                                                       [](double tolerance) { return tolerance > 0.0; });
                    return anyRegion ? std::numeric_limits<unsigned int>::max()
                                     : static_cast<unsigned int>(centers_.size());
                }

            private:
                ob::StateSamplerPtr sampler_;
                std::vector<ob::State *> centers_;
                std::vector<double> tolerances_;
                mutable std::size_t next_{0};
            };

            std::string resultName(v1::ResultCode code)
            {
                return v1::ResultCode_Name(code);
            }

            /** Turns planner progress into the stream of updates for one request, on the planner thread: keeps
                costs strictly decreasing, honours the minimum interval and never blocks. */
            class UpdateStream
            {
            public:
                UpdateStream(const PlanSessionPtr &session, const std::vector<std::string> &jointNames,
                             const std::string &plannerId, const PlanRunner::UpdateObserver &observer)
                    : session_(session),
                      job_(session->job()),
                      jointNames_(jointNames),
                      plannerId_(plannerId),
                      observer_(observer)
                {
                    minInterval_ = std::chrono::duration_cast<SteadyClock::duration>(
                        std::chrono::duration<double>(job_.request.min_update_interval()));
                }

                void setStatisticsSource(std::function<v1::PlanStatistics()> source)
                {
                    statistics_ = std::move(source);
                }
                /** From now on every update carries the statistics of this moment. */
                void freezeStatistics()
                {
                    if (statistics_)
                    {
                        statistics_ = [frozen = statistics_()] { return frozen; };
                    }
                }
                void setPlanningStarted() { planningStartedUnixNanos_ = unixNanos(); }

                /** A candidate path from the planner. Emits it, holds it for the interval, or ignores it. */
                void offer(double cost, Waypoints waypoints)
                {
                    const auto now = SteadyClock::now();
                    if (!(cost < bestCost_) || !std::isfinite(cost))
                    {
                        return;
                    }
                    bestCost_ = cost;
                    best_ = std::move(waypoints);
                    bestFoundAt_ = now;
                    bestFoundUnixNanos_ = unixNanos();
                    if (!firstSolution_)
                    {
                        firstSolution_ = secondsBetween(job_.received, now);
                    }
                    held_ = true;
                    flushIfDue(now);
                }

                /** Sends a held improvement whose interval has passed. */
                void flushIfDue(SteadyClock::time_point now)
                {
                    if (!held_ || (sentAny_ && now - lastSent_ < minInterval_))
                    {
                        return;
                    }
                    held_ = false;
                    sentAny_ = true;
                    lastSent_ = now;
                    send(makeUpdate(v1::IMPROVED, v1::RESULT_CODE_UNSPECIFIED, bestCost_, best_, bestFoundAt_,
                                    bestFoundUnixNanos_, -1, ""),
                         false);
                    ++improvedSent_;
                }

                void sendFinal(v1::ResultCode code, double cost, const Waypoints &path, int reachedGoal,
                               const std::string &message)
                {
                    const auto now = SteadyClock::now();
                    send(makeUpdate(v1::FINAL, code, cost, path, now, unixNanos(), reachedGoal, message), true);
                }

                double bestCost() const { return bestCost_; }
                const Waypoints &bestPath() const { return best_; }
                std::optional<double> timeToFirstSolution() const { return firstSolution_; }
                std::size_t improvedSent() const { return improvedSent_; }

            private:
                void send(v1::PlanUpdate update, bool isFinal)
                {
                    if (observer_)
                    {
                        session_->publish(update, isFinal);
                        observer_(job_, update);
                    }
                    else
                    {
                        session_->publish(std::move(update), isFinal);
                    }
                }

                v1::PlanUpdate makeUpdate(v1::UpdateKind kind, v1::ResultCode code, double cost, const Waypoints &path,
                                          SteadyClock::time_point foundAt, std::int64_t foundUnixNanos, int reachedGoal,
                                          const std::string &message)
                {
                    v1::PlanUpdate update;
                    update.set_request_id(job_.request.request_id());
                    update.set_sequence(++sequence_);
                    update.set_elapsed(secondsBetween(job_.received, foundAt));
                    update.set_kind(kind);
                    update.set_code(code);
                    update.set_cost(std::isfinite(cost) ? cost : 0.0);
                    update.set_planner_id(plannerId_);
                    update.set_reached_goal_index(reachedGoal);
                    update.set_message(message);
                    auto *out = update.mutable_path();
                    for (const auto &name : jointNames_)
                    {
                        out->add_joint_names(name);
                    }
                    for (const auto &waypoint : path)
                    {
                        auto *w = out->add_waypoints();
                        w->mutable_positions()->Add(waypoint.begin(), waypoint.end());
                    }
                    if (statistics_)
                    {
                        *update.mutable_statistics() = statistics_();
                    }
                    auto *timing = update.mutable_timing();
                    timing->set_received_unix_nanos(job_.receivedUnixNanos);
                    timing->set_planning_started_unix_nanos(planningStartedUnixNanos_);
                    timing->set_found_unix_nanos(foundUnixNanos);
                    timing->set_sent_unix_nanos(unixNanos());
                    return update;
                }

                PlanSessionPtr session_;
                const PlanJob &job_;
                const std::vector<std::string> &jointNames_;
                std::string plannerId_;
                const PlanRunner::UpdateObserver &observer_;
                std::function<v1::PlanStatistics()> statistics_;
                SteadyClock::duration minInterval_{};
                double bestCost_{std::numeric_limits<double>::infinity()};
                Waypoints best_;
                SteadyClock::time_point bestFoundAt_{};
                std::int64_t bestFoundUnixNanos_{0};
                std::int64_t planningStartedUnixNanos_{0};
                std::optional<double> firstSolution_;
                bool held_{false};
                bool sentAny_{false};
                SteadyClock::time_point lastSent_{};
                std::uint64_t sequence_{0};
                std::size_t improvedSent_{0};
            };

            std::vector<double> toReals(const ob::StateSpacePtr &space, const ob::State *state)
            {
                std::vector<double> reals;
                space->copyToReals(reals, state);
                return reals;
            }

            /** The planner's progress property whose name starts with prefix (e.g. "iterations"), if any. */
            std::function<std::string()> progressProperty(const ob::PlannerPtr &planner, const std::string &prefix)
            {
                for (const auto &[name, property] : planner->getPlannerProgressProperties())
                {
                    if (name.rfind(prefix, 0) == 0)
                    {
                        return property;
                    }
                }
                return {};
            }

            /** Progress property "iterations ..." of a planner, if it has one. */
            std::function<std::string()> iterationProperty(const ob::PlannerPtr &planner)
            {
                return progressProperty(planner, "iterations");
            }

            /** The request's 64-bit seed as the planners' 32-bit one; 0 (unseeded) stays 0 and no other seed
                becomes 0. */
            std::uint32_t plannerSeed(std::uint64_t seed)
            {
                if (seed == 0u)
                {
                    return 0u;
                }
                const auto folded = static_cast<std::uint32_t>(seed ^ (seed >> 32u));
                return folded != 0u ? folded : 1u;
            }

            std::uint64_t parseCount(const std::string &text)
            {
                try
                {
                    return static_cast<std::uint64_t>(std::stod(text));
                }
                catch (...)
                {
                    return 0;
                }
            }
        }  // namespace

        PlanRunner::PlanRunner(unsigned int workerIndex, Metrics &metrics, UpdateObserver observer,
                               StartObserver startObserver)
            : workerIndex_(workerIndex),
              metrics_(metrics),
              observer_(std::move(observer)),
              startObserver_(std::move(startObserver))
        {
        }

        PlanRunner::Context &PlanRunner::contextFor(const PlanningWorld &world)
        {
            if (context_ && context_->worldKey == world.key())
            {
                return *context_;
            }
            auto context = std::make_unique<Context>();
            context->worldKey = world.key();
            context->setup = world.makeSetup();
            context->collisionChecks = std::make_shared<std::atomic<std::uint64_t>>(0);
            context->samples = std::make_shared<std::atomic<std::uint64_t>>(0);
            const auto &si = context->setup->getSpaceInformation();
            si->setStateValidityChecker(
                std::make_shared<CountingValidityChecker>(si, si->getStateValidityChecker(), context->collisionChecks));
            auto samples = context->samples;
            si->getStateSpace()->setStateSamplerAllocator(
                [samples](const ob::StateSpace *space) -> ob::StateSamplerPtr
                { return std::make_shared<CountingSampler>(space, space->allocDefaultStateSampler(), samples); });
            si->setup();
            context_ = std::move(context);
            return *context_;
        }

        ompl::base::PlannerPtr PlanRunner::plannerFor(Context &context, const std::string &plannerId)
        {
            auto it = context.planners.find(plannerId);
            if (it != context.planners.end())
            {
                return it->second;
            }
            auto planner = PlannerFactory::create(plannerId, context.setup->getSpaceInformation());
            context.planners.emplace(plannerId, planner);
            return planner;
        }

        void PlanRunner::run(const PlanSessionPtr &session)
        {
            const PlanJob &job = session->job();
            // A plan cancelled while it waited goes straight to its FINAL: it never ran.
            if (startObserver_ && !session->cancelled())
            {
                const auto reports = session->lockStateReports();
                startObserver_(job);
            }
            const auto &jointNames = job.world->jointNames();
            UpdateStream stream(session, jointNames, job.plannerId, observer_);
            v1::ResultCode code = v1::NO_SOLUTION_IN_TIME;
            std::string message;
            double finalCost = std::numeric_limits<double>::infinity();
            Waypoints finalPath;
            int reachedGoal = -1;
            std::uint64_t checksBefore = 0;
            Context *context = nullptr;

            try
            {
                if (session->cancelled())
                {
                    throw v1::ResultCode(v1::CANCELLED);
                }
                context = &contextFor(*job.world);
                checksBefore = context->collisionChecks->load();
                const std::uint64_t samplesBefore = context->samples->load();
                const auto setup = context->setup;
                const auto &si = setup->getSpaceInformation();
                const auto &space = si->getStateSpace();
                auto planner = plannerFor(*context, job.plannerId);
                auto iterations = iterationProperty(planner);
                const auto solveStarted = SteadyClock::now();
                auto checks = context->collisionChecks;
                auto samples = context->samples;
                stream.setStatisticsSource(
                    [=]
                    {
                        v1::PlanStatistics statistics;
                        statistics.set_collision_checks(checks->load() - checksBefore);
                        statistics.set_samples(samples->load() - samplesBefore);
                        statistics.set_iterations(iterations ? parseCount(iterations()) : 0);
                        statistics.set_planner_time(secondsBetween(solveStarted, SteadyClock::now()));
                        return statistics;
                    });

                // Start.
                ob::ScopedState<> start(space);
                if (job.start)
                {
                    space->copyFromReals(start.get(), *job.start);
                }
                else
                {
                    si->copyState(start.get(), setup->getProblemDefinition()->getStartState(0));
                }
                if (!si->satisfiesBounds(start.get()))
                {
                    message = "start_state is outside the joint bounds";
                    throw v1::ResultCode(v1::START_OUT_OF_BOUNDS);
                }
                if (!si->isValid(start.get()))
                {
                    message = "start_state is in collision";
                    throw v1::ResultCode(v1::START_IN_COLLISION);
                }

                // Goals: keep the usable ones, remembering their index in the request.
                ob::GoalPtr goal;
                std::vector<GoalSpec> usable;
                std::vector<int> usableIndex;
                if (job.goals.empty())
                {
                    goal = setup->getProblemDefinition()->getGoal();
                }
                else
                {
                    std::size_t outOfBounds = 0;
                    ob::ScopedState<> probe(space);
                    for (std::size_t i = 0; i < job.goals.size(); ++i)
                    {
                        space->copyFromReals(probe.get(), job.goals[i].center);
                        const bool inBounds = si->satisfiesBounds(probe.get());
                        const bool regionHasRoom = job.goals[i].tolerance > 0.0;
                        if (!inBounds && !regionHasRoom)
                        {
                            ++outOfBounds;
                            continue;
                        }
                        if (!regionHasRoom && !si->isValid(probe.get()))
                        {
                            continue;
                        }
                        usable.push_back(job.goals[i]);
                        usableIndex.push_back(static_cast<int>(i));
                    }
                    if (usable.empty())
                    {
                        if (outOfBounds == job.goals.size())
                        {
                            message = "every goal is outside the joint bounds";
                            throw v1::ResultCode(v1::GOAL_UNREACHABLE);
                        }
                        message = "every goal is in collision or outside the joint bounds";
                        throw v1::ResultCode(v1::GOAL_IN_COLLISION);
                    }
                    goal = std::make_shared<AnyOfJointGoals>(si, usable);
                }

                auto pdef = std::make_shared<ob::ProblemDefinition>(si);
                pdef->addStartState(start);
                pdef->setGoal(goal);
                // A built-in scene's sampling guide (goal_approach, start_retreat) holds only for the scene's
                // own start and goal; the request's own approaches and retreat join what is left of it.
                std::vector<informed::GuidePath> guidePaths;
                if (const auto *guided = dynamic_cast<const informed::GuidedPathLengthObjective *>(
                        setup->getProblemDefinition()->getOptimizationObjective().get()))
                {
                    informed::SamplingGuidePtr builtin = guided->guide();
                    if (job.start)
                    {
                        builtin = builtin->without(informed::GuideAnchor::Start);
                    }
                    if (!job.goals.empty())
                    {
                        builtin = builtin->without(informed::GuideAnchor::Goal);
                    }
                    guidePaths = builtin->paths();
                }
                const auto startReals = toReals(space, start.get());
                auto addLinearMotion = [&](const scene::LinearMotionSpec &spec, const std::string &field,
                                           informed::GuideAnchor anchor, const std::vector<double> &root)
                {
                    try
                    {
                        guidePaths.push_back(
                            scene::linearMotionGuidePath(spec, field, anchor, root, *job.world->chainRobot(), *si));
                    }
                    catch (const scene::LinearMotionError &error)
                    {
                        // A line the arm cannot follow is a goal it cannot reach that way; a blocked one is a
                        // collision of the root it leaves from.
                        message = error.what();
                        const bool collides = error.reason() == scene::LinearMotionError::Reason::Collides;
                        throw v1::ResultCode(!collides                                ? v1::GOAL_UNREACHABLE
                                             : anchor == informed::GuideAnchor::Start ? v1::START_IN_COLLISION
                                                                                      : v1::GOAL_IN_COLLISION);
                    }
                };
                if (job.startRetreat)
                {
                    addLinearMotion(*job.startRetreat, "start_retreat", informed::GuideAnchor::Start, startReals);
                }
                for (std::size_t i = 0; i < usable.size(); ++i)
                {
                    if (usable[i].approach)
                    {
                        addLinearMotion(*usable[i].approach, "goals[" + std::to_string(usableIndex[i]) + "].approach",
                                        informed::GuideAnchor::Goal, usable[i].center);
                    }
                }
                // The context's space keeps no guide from an earlier request, and always counts its samples.
                auto samplesCount = context->samples;
                std::shared_ptr<ob::OptimizationObjective> objective;
                if (!guidePaths.empty())
                {
                    auto guide = std::make_shared<const informed::SamplingGuide>(std::move(guidePaths));
                    objective = std::make_shared<informed::GuidedPathLengthObjective>(si, guide);
                    space->setStateSamplerAllocator(
                        [guide, samplesCount](const ob::StateSpace *owner) -> ob::StateSamplerPtr
                        {
                            return std::make_shared<CountingSampler>(
                                owner, std::make_shared<informed::GuidedStateSampler>(owner, guide), samplesCount);
                        });
                }
                else
                {
                    objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
                    space->setStateSamplerAllocator(
                        [samplesCount](const ob::StateSpace *owner) -> ob::StateSamplerPtr {
                            return std::make_shared<CountingSampler>(owner, owner->allocDefaultStateSampler(),
                                                                     samplesCount);
                        });
                }
                const double threshold = job.request.cost_threshold();
                // OMPL's objectives are satisfied by costs strictly below the threshold; the API says "at most".
                objective->setCostThreshold(ob::Cost(
                    threshold > 0.0 ? std::nextafter(threshold, std::numeric_limits<double>::infinity()) : 0.0));
                pdef->setOptimizationObjective(objective);

                // The callback's states may be goal-to-start and may omit the endpoints (RRT* does both); turn
                // them into a start-to-goal path with both ends.
                auto normalise = [&, goal](Waypoints waypoints)
                {
                    if (waypoints.empty())
                    {
                        return waypoints;
                    }
                    auto distanceToStart = [&](const std::vector<double> &q)
                    {
                        double sum = 0.0;
                        for (std::size_t i = 0; i < q.size() && i < startReals.size(); ++i)
                        {
                            sum += (q[i] - startReals[i]) * (q[i] - startReals[i]);
                        }
                        return std::sqrt(sum);
                    };
                    if (distanceToStart(waypoints.back()) < distanceToStart(waypoints.front()))
                    {
                        std::reverse(waypoints.begin(), waypoints.end());
                    }
                    if (distanceToStart(waypoints.front()) > 1e-12)
                    {
                        waypoints.insert(waypoints.begin(), startReals);
                    }
                    ob::ScopedState<> last(space);
                    space->copyFromReals(last.get(), waypoints.back());
                    if (!goal->isSatisfied(last.get()))
                    {
                        if (auto *region = dynamic_cast<ob::GoalSampleableRegion *>(goal.get());
                            region != nullptr && region->maxSampleCount() > 0 &&
                            region->maxSampleCount() < std::numeric_limits<unsigned int>::max())
                        {
                            // The nearest of a countable goal set is the endpoint the planner left out.
                            ob::ScopedState<> candidate(space);
                            ob::ScopedState<> nearest(space);
                            double best = std::numeric_limits<double>::infinity();
                            if (auto *states = dynamic_cast<ob::GoalStates *>(goal.get()))
                            {
                                for (std::size_t i = 0; i < states->getStateCount(); ++i)
                                {
                                    const double d = si->distance(last.get(), states->getState(i));
                                    if (d < best)
                                    {
                                        best = d;
                                        si->copyState(nearest.get(), states->getState(i));
                                    }
                                }
                            }
                            else
                            {
                                for (unsigned int i = 0; i < region->maxSampleCount(); ++i)
                                {
                                    region->sampleGoal(candidate.get());
                                    const double d = si->distance(last.get(), candidate.get());
                                    if (d < best)
                                    {
                                        best = d;
                                        si->copyState(nearest.get(), candidate.get());
                                    }
                                }
                            }
                            if (std::isfinite(best))
                            {
                                waypoints.push_back(toReals(space, nearest.get()));
                            }
                        }
                    }
                    return waypoints;
                };

                pdef->setIntermediateSolutionCallback(
                    [&](const ob::Planner *, const std::vector<const ob::State *> &states, const ob::Cost cost)
                    {
                        Waypoints waypoints;
                        waypoints.reserve(states.size() + 2);
                        for (const auto *state : states)
                        {
                            waypoints.push_back(toReals(space, state));
                        }
                        stream.offer(cost.value(), normalise(std::move(waypoints)));
                    });

                // Planners that do not report intermediate solutions still store them in the problem
                // definition; look there every few milliseconds from the termination check.
                auto lastPoll = SteadyClock::now();
                const auto pollPeriod = std::chrono::milliseconds(2);
                auto pollDefinition = [&]
                {
                    const auto now = SteadyClock::now();
                    stream.flushIfDue(now);
                    if (now - lastPoll < pollPeriod)
                    {
                        return;
                    }
                    lastPoll = now;
                    if (!pdef->hasExactSolution())
                    {
                        return;
                    }
                    auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
                    if (!path)
                    {
                        return;
                    }
                    const double cost = path->cost(objective).value();
                    if (cost < stream.bestCost())
                    {
                        Waypoints waypoints;
                        for (const auto *state : path->getStates())
                        {
                            waypoints.push_back(toReals(space, state));
                        }
                        stream.offer(cost, std::move(waypoints));
                    }
                };

                // Keep a little of the budget for simplification, and a little for the FINAL write.
                const auto budget = job.deadline - SteadyClock::now();
                const auto reserve = job.request.simplify()
                                         ? std::min<SteadyClock::duration>(budget / 10, std::chrono::milliseconds(200))
                                         : SteadyClock::duration::zero();
                const auto solveDeadline = job.deadline - reserve - std::chrono::microseconds(500);
                ob::PlannerTerminationCondition ptc(
                    [&]
                    {
                        pollDefinition();
                        return session->cancelled() || SteadyClock::now() >= solveDeadline ||
                               (threshold > 0.0 && stream.bestCost() <= threshold);
                    });

                // Our planners draw from their own RNG when given a seed, so a seeded request repeats itself
                // whatever else the process runs; set it on every request because planners are reused.
                if (planner->params().hasParam("seed"))
                {
                    planner->params().setParam("seed", std::to_string(plannerSeed(job.request.seed())));
                }
                planner->clear();
                // Our planners' samples bypass the space's counting sampler (OMPL's informed sampler allocates
                // its own, a seeded one draws itself); they check each sample once, so their sampled-state
                // checks count them. Read after clear(), which zeroes them.
                auto sampledStates = planner->params().hasParam("seed")
                                         ? progressProperty(planner, "state collision checks")
                                         : std::function<std::string()>();
                if (sampledStates)
                {
                    stream.setStatisticsSource(
                        [=]
                        {
                            v1::PlanStatistics statistics;
                            statistics.set_collision_checks(checks->load() - checksBefore);
                            statistics.set_samples(parseCount(sampledStates()));
                            statistics.set_iterations(iterations ? parseCount(iterations()) : 0);
                            statistics.set_planner_time(secondsBetween(solveStarted, SteadyClock::now()));
                            return statistics;
                        });
                }
                planner->setProblemDefinition(pdef);
                stream.setPlanningStarted();
                planner->solve(ptc);
                pollDefinition();

                // The best path: the problem definition's if it is exact, else the best streamed.
                std::shared_ptr<og::PathGeometric> best;
                if (pdef->hasExactSolution())
                {
                    best = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
                }
                if (best && best->cost(objective).value() <= stream.bestCost())
                {
                    if (job.request.simplify() && !session->cancelled() && SteadyClock::now() < job.deadline)
                    {
                        og::PathSimplifier simplifier(si, goal, objective);
                        auto simplified = std::make_shared<og::PathGeometric>(*best);
                        simplifier.simplify(*simplified, ob::timedPlannerTerminationCondition(std::max(
                                                             0.0, secondsBetween(SteadyClock::now(), job.deadline))));
                        if (simplified->check() && simplified->cost(objective).value() <= best->cost(objective).value())
                        {
                            best = simplified;
                        }
                    }
                    finalCost = best->cost(objective).value();
                    for (const auto *state : best->getStates())
                    {
                        finalPath.push_back(toReals(space, state));
                    }
                }
                else if (std::isfinite(stream.bestCost()))
                {
                    finalCost = stream.bestCost();
                    finalPath = stream.bestPath();
                }

                if (!finalPath.empty())
                {
                    code = session->cancelled() ? v1::CANCELLED : v1::SUCCESS;
                    if (!usable.empty())
                    {
                        ob::ScopedState<> last(space);
                        space->copyFromReals(last.get(), finalPath.back());
                        double bestDistance = std::numeric_limits<double>::infinity();
                        ob::ScopedState<> center(space);
                        for (std::size_t i = 0; i < usable.size(); ++i)
                        {
                            space->copyFromReals(center.get(), usable[i].center);
                            const double d =
                                std::max(0.0, si->distance(last.get(), center.get()) - usable[i].tolerance);
                            if (d < bestDistance)
                            {
                                bestDistance = d;
                                reachedGoal = usableIndex[i];
                            }
                        }
                    }
                    else
                    {
                        reachedGoal = 0;
                    }
                }
                else
                {
                    code = session->cancelled() ? v1::CANCELLED : v1::NO_SOLUTION_IN_TIME;
                    if (code == v1::CANCELLED)
                    {
                        message = session->cancelReason() == CancelReason::Shutdown ? "server is shutting down"
                                                                                    : "cancelled by the client";
                    }
                }
                // clear() zeroes the planners' counters (iterations, samples) and the FINAL update is sent after it.
                stream.freezeStatistics();
                planner->clear();
            }
            catch (v1::ResultCode early)
            {
                code = early;
                if (code == v1::CANCELLED && message.empty())
                {
                    message = session->cancelReason() == CancelReason::Shutdown ? "server is shutting down"
                                                                                : "cancelled by the client";
                }
            }
            catch (const std::exception &error)
            {
                code = v1::NO_SOLUTION_IN_TIME;
                message = std::string("planner error: ") + error.what();
            }

            if (!std::isfinite(finalCost))
            {
                finalCost = 0.0;
            }
            // Metrics and the log line first: once the FINAL is out, the client may send its next request, and
            // this worker should be free for it by then.

            const auto finished = SteadyClock::now();
            const double duration = secondsBetween(job.received, finished);
            std::string base, heuristic;
            splitPlannerId(job.plannerId, base, heuristic);
            metrics_.countPlanRequest(base, resultName(code));
            metrics_.observePlanDuration(duration);
            if (stream.timeToFirstSolution())
            {
                metrics_.observeTimeToFirstSolution(*stream.timeToFirstSolution());
            }
            if (context != nullptr)
            {
                metrics_.countCollisionChecks(static_cast<double>(context->collisionChecks->load() - checksBefore));
            }
            spdlog::info(
                "plan request_id={} scene={} planner={} budget={:.3f} outcome={} t_first={} cost={} improvements={} "
                "duration={:.4f} worker={}{}{}",
                job.request.request_id().empty() ? "-" : job.request.request_id(), job.world->label(), job.plannerId,
                job.request.allowed_planning_time(), resultName(code),
                stream.timeToFirstSolution() ? fmt::format("{:.4f}", *stream.timeToFirstSolution()) : "none",
                finalPath.empty() ? "none" : fmt::format("{:.6g}", finalCost), stream.improvedSent(), duration,
                workerIndex_, message.empty() ? "" : " message=", message);
            stream.sendFinal(code, finalCost, finalPath, reachedGoal, message);
        }
    }  // namespace server
}  // namespace gitstar
