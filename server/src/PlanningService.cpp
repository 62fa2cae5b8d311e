#include "gitstar/server/PlanningService.h"

#include <sstream>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "gitstar/planner/Version.h"
#include "gitstar/planner/bench/PlannerFactory.h"
#include "gitstar/planner/robot/BuiltinArm.h"
#include "gitstar/planner/robot/KinematicChain.h"
#include "gitstar/planner/scene/BuiltinScenes.h"
#include "gitstar/planner/scene/SceneHash.h"
#include "gitstar/server/LatestWinsSlot.h"
#include "gitstar/server/StatusNames.h"

namespace gitstar
{
    namespace server
    {
        namespace
        {
            std::int64_t unixNanosNow()
            {
                return std::chrono::duration_cast<std::chrono::nanoseconds>(
                           std::chrono::system_clock::now().time_since_epoch())
                    .count();
            }

            /** A plan refused before it was queued: finishes at once with the status. */
            class RefusedPlan : public grpc::ServerWriteReactor<v1::PlanUpdate>
            {
            public:
                explicit RefusedPlan(const grpc::Status &status) { Finish(status); }
                void OnDone() override { delete this; }
            };

            /** One Plan stream. Updates arrive from the worker through deliver(); at most one write is in flight
                and a newer IMPROVED replaces one still waiting. The FINAL update is written, then the stream
                finishes OK. If the client goes away, the stream finishes CANCELLED and the worker is told. */
            class PlanStream : public grpc::ServerWriteReactor<v1::PlanUpdate>, public UpdateSink
            {
            public:
                PlanStream(PlanningService &service, PlanSessionPtr session)
                    : service_(service), session_(std::move(session))
                {
                    session_->attach(this);
                }

                /** Queues the job; returns false (and finishes the stream) if the queue is full. */
                bool admit()
                {
                    {
                        // Reported while locked: a worker that takes the plan at once reports its start after this.
                        const auto reports = session_->lockStateReports();
                        if (service_.pool().trySubmit(session_))
                        {
                            if (PlanQueueObserver *observer = service_.queueObserver())
                            {
                                observer->onQueued(session_->job());
                            }
                            return true;
                        }
                    }
                    std::ostringstream message;
                    message << "admission queue is full (" << service_.pool().workers() << " workers busy, "
                            << service_.pool().queueDepthLimit() << " waiting); retry later";
                    finishOnce(grpc::Status(grpc::StatusCode::RESOURCE_EXHAUSTED, message.str()));
                    return false;
                }

                void deliver(v1::PlanUpdate update, bool isFinal) override
                {
                    std::lock_guard<std::recursive_mutex> lock(mutex_);
                    if (finished_)
                    {
                        return;
                    }
                    if (const v1::PlanUpdate *next = slot_.offer(std::move(update), isFinal))
                    {
                        startWrite(next);
                    }
                }

                void OnWriteDone(bool ok) override
                {
                    std::lock_guard<std::recursive_mutex> lock(mutex_);
                    if (!ok)
                    {
                        // The client is gone: nothing more can be written.
                        slot_.close();
                        session_->cancel(CancelReason::Client);
                        finishOnce(grpc::Status(grpc::StatusCode::CANCELLED, "stream closed by the client"));
                        return;
                    }
                    const bool wroteFinal = slot_.inFlightIsFinal();
                    if (const v1::PlanUpdate *next = slot_.writeDone())
                    {
                        startWrite(next);
                        return;
                    }
                    if (wroteFinal)
                    {
                        finishOnce(grpc::Status::OK);
                    }
                }

                void OnCancel() override
                {
                    session_->cancel(CancelReason::Client);
                    bool withdrawn = false;
                    {
                        const auto reports = session_->lockStateReports();
                        withdrawn = service_.pool().withdraw(session_);
                        // It will never run, so no FINAL will report its end: report it here.
                        if (withdrawn && service_.queueObserver() != nullptr)
                        {
                            service_.queueObserver()->onWithdrawn(session_->job());
                        }
                    }
                    std::lock_guard<std::recursive_mutex> lock(mutex_);
                    // A job still in the queue will never write; one that is running ends with a FINAL whose
                    // write fails, which finishes the stream in OnWriteDone.
                    if (withdrawn && !slot_.writing())
                    {
                        slot_.close();
                        finishOnce(grpc::Status(grpc::StatusCode::CANCELLED, "cancelled before planning started"));
                    }
                }

                void OnDone() override
                {
                    session_->detach();
                    service_.streamDone(session_);
                    delete this;
                }

            private:
                void startWrite(const v1::PlanUpdate *update)
                {
                    service_.metrics().countUpdatesStreamed(1.0);
                    StartWrite(update);
                }

                void finishOnce(const grpc::Status &status)
                {
                    if (!finished_)
                    {
                        finished_ = true;
                        Finish(status);
                    }
                }

                PlanningService &service_;
                PlanSessionPtr session_;
                // Recursive because gRPC may, in principle, run a reaction inline from StartWrite.
                std::recursive_mutex mutex_;
                LatestWinsSlot<v1::PlanUpdate> slot_;
                bool finished_{false};
            };

            std::string problemKey(const problems::ProblemSpec &spec)
            {
                std::ostringstream key;
                key << "problem:" << spec.name << "/" << spec.dimension << "/" << spec.instance;
                return key.str();
            }

            void fillSceneRef(const SceneGeometry &scene, bool alreadyPresent, v1::SceneRef &ref)
            {
                ref.set_id(scene.id());
                ref.set_name(scene.scene().name());
                ref.set_object_count(static_cast<std::uint32_t>(scene.scene().objects_size()));
                ref.set_size_bytes(scene.sizeBytes());
                ref.set_already_present(alreadyPresent);
            }

            grpc::ServerUnaryReactor *finishUnary(grpc::CallbackServerContext *context, const grpc::Status &status)
            {
                auto *reactor = context->DefaultReactor();
                reactor->Finish(status);
                return reactor;
            }
        }  // namespace

        PlanningWorldPtr ProblemCatalog::get(const problems::ProblemSpec &spec)
        {
            const std::string key = problemKey(spec);
            std::lock_guard<std::mutex> lock(mutex_);
            auto it = worlds_.find(key);
            if (it != worlds_.end())
            {
                return it->second;
            }
            auto world = makeProblemWorld(problems::makeProblem(spec), key);
            worlds_.emplace(key, world);
            return world;
        }

        std::string defaultPlannerName()
        {
            for (const char *name : {"gitstar", "eitstar", "rrtconnect"})
            {
                if (PlannerFactory::isKnown(name))
                {
                    return name;
                }
            }
            return "rrtconnect";
        }

        PlanningService::PlanningService(ServiceSettings settings, WorkerPool &pool, SceneCache &cache,
                                         Metrics &metrics, PlanQueueObserver *queueObserver)
            : settings_(std::move(settings)),
              pool_(pool),
              cache_(cache),
              metrics_(metrics),
              queueObserver_(queueObserver),
              evaluations_(EvaluationLimits{settings_.limits.maxBudget, settings_.maxEvaluationRuns}, pool, metrics)
        {
            if (settings_.defaultPlanner.empty())
            {
                settings_.defaultPlanner = defaultPlannerName();
            }
        }

        grpc::Status PlanningService::storeScene(const v1::Scene &scene, const std::string &field,
                                                 SceneGeometryPtr &stored, bool &alreadyPresent)
        {
            if (auto status = validateScene(scene, field, settings_.limits); !status.ok())
            {
                return status;
            }
            const std::string id = sceneContentId(scene);
            if (auto existing = cache_.peek(id))
            {
                stored = cache_.put(id, existing, existing->sizeBytes()).first;
                alreadyPresent = true;
                return grpc::Status::OK;
            }
            std::shared_ptr<const SceneGeometry> geometry;
            try
            {
                geometry = std::make_shared<const SceneGeometry>(scene);
            }
            catch (const std::exception &error)
            {
                return invalidField(field, error.what());
            }
            if (geometry->sizeBytes() > cache_.budget())
            {
                return grpc::Status(grpc::StatusCode::RESOURCE_EXHAUSTED,
                                    field + ": scene needs " + std::to_string(geometry->sizeBytes()) +
                                        " bytes, more than the whole scene cache (" + std::to_string(cache_.budget()) +
                                        ")");
            }
            auto [value, present] = cache_.put(id, geometry, geometry->sizeBytes());
            stored = value;
            alreadyPresent = present;
            return grpc::Status::OK;
        }

        grpc::ServerUnaryReactor *PlanningService::PutScene(grpc::CallbackServerContext *context,
                                                            const v1::Scene *request, v1::SceneRef *response)
        {
            SceneGeometryPtr stored;
            bool alreadyPresent = false;
            auto status = storeScene(*request, "scene", stored, alreadyPresent);
            if (status.ok())
            {
                fillSceneRef(*stored, alreadyPresent, *response);
                spdlog::info("put_scene id={} objects={} bytes={} already_present={}", stored->id(),
                             request->objects_size(), stored->sizeBytes(), alreadyPresent);
            }
            return finishUnary(context, status);
        }

        grpc::ServerUnaryReactor *PlanningService::GetScene(grpc::CallbackServerContext *context,
                                                            const v1::GetSceneRequest *request, v1::Scene *response)
        {
            auto scene = cache_.get(request->id());
            if (!scene)
            {
                return finishUnary(context,
                                   grpc::Status(grpc::StatusCode::NOT_FOUND, "id: no scene with this id is stored"));
            }
            *response = scene->scene();
            return finishUnary(context, grpc::Status::OK);
        }

        grpc::ServerUnaryReactor *PlanningService::ListScenes(grpc::CallbackServerContext *context,
                                                              const v1::ListScenesRequest *,
                                                              v1::ListScenesResponse *response)
        {
            for (const auto &[id, scene] : cache_.list())
            {
                fillSceneRef(*scene, true, *response->add_scenes());
            }
            return finishUnary(context, grpc::Status::OK);
        }

        grpc::ServerUnaryReactor *PlanningService::DeleteScene(grpc::CallbackServerContext *context,
                                                               const v1::DeleteSceneRequest *request,
                                                               v1::DeleteSceneResponse *response)
        {
            if (!cache_.erase(request->id()))
            {
                return finishUnary(context,
                                   grpc::Status(grpc::StatusCode::NOT_FOUND, "id: no scene with this id is stored"));
            }
            response->set_deleted(true);
            return finishUnary(context, grpc::Status::OK);
        }

        grpc::ServerUnaryReactor *PlanningService::GetServerInfo(grpc::CallbackServerContext *context,
                                                                 const v1::GetServerInfoRequest *,
                                                                 v1::ServerInfo *response)
        {
            response->set_version(gitstar::version());
            for (const auto &name : PlannerFactory::names())
            {
                response->add_planners(name);
            }
            response->set_default_planner(settings_.defaultPlanner);
            for (const auto &name : heuristicNames())
            {
                response->add_heuristics(name);
            }
            for (const auto &name : problems::builtinProblemNames())
            {
                response->add_problems(name);
            }
            // Point robots plan in stored scenes; the built-in arm in the built-in scenes (as problems) and in stored
            // or inline scenes, like a URDF robot.
            response->add_robots("point");
            response->add_robots(robot::builtinArmName);
            for (const auto &name : scene::builtinSceneNames())
            {
                response->add_scenes(name);
            }
            response->set_workers(pool_.workers());
            response->set_queue_depth(static_cast<std::uint32_t>(pool_.queueDepthLimit()));
            response->set_max_budget(settings_.limits.maxBudget);
            response->set_max_message_bytes(settings_.maxMessageBytes);
            response->set_scene_cache_bytes(cache_.budget());
            return finishUnary(context, grpc::Status::OK);
        }

        grpc::ServerUnaryReactor *PlanningService::Evaluate(grpc::CallbackServerContext *context,
                                                            const v1::EvaluateRequest *request,
                                                            v1::EvaluateResponse *response)
        {
            return evaluations_.start(context, request, response);
        }

        namespace
        {
            /** A request's approach or retreat for the robot of world, refused if the robot has no such link. */
            grpc::Status resolveLinearMotion(const v1::LinearMotion &motion, const std::string &field,
                                             const PlanningWorld &world, std::optional<scene::LinearMotionSpec> &spec)
            {
                const auto robot = world.chainRobot();
                if (!robot)
                {
                    return invalidField(field, "the robot of " + world.label() +
                                                   " has no links; approach and retreat need a chain robot");
                }
                const robot::KinematicChain &chain = *robot->chain();
                if (chain.linkIndex(motion.link()) < 0)
                {
                    // A long URDF would make a long message; a few names show what the robot calls its links.
                    constexpr std::size_t shown = 16;
                    std::string names;
                    for (std::size_t i = 0; i < chain.links().size() && i < shown; ++i)
                    {
                        names += (names.empty() ? "" : ", ") + chain.links()[i].name;
                    }
                    if (chain.links().size() > shown)
                    {
                        names += ", ...";
                    }
                    return invalidField(field + ".link",
                                        "the robot has no link '" + motion.link() + "' (it has " + names + ")");
                }
                scene::LinearMotionSpec converted;
                converted.link = motion.link();
                converted.direction =
                    Eigen::Vector3d(motion.direction(0), motion.direction(1), motion.direction(2)).normalized();
                converted.inLinkFrame = motion.link_frame();
                converted.distance = motion.distance();
                spec = std::move(converted);
                return grpc::Status::OK;
            }
        }  // namespace

        grpc::Status PlanningService::resolve(const v1::PlanRequest &request, PlanJob &job)
        {
            // Planner and heuristic.
            std::string plannerName, heuristic;
            splitPlannerId(request.planner_id(), plannerName, heuristic);
            if (plannerName.empty())
            {
                plannerName = settings_.defaultPlanner;
            }
            if (heuristic.empty())
            {
                heuristic = request.heuristic();
            }
            if (!PlannerFactory::isKnown(plannerName))
            {
                return grpc::Status(grpc::StatusCode::NOT_FOUND,
                                    "planner_id: unknown planner '" + plannerName + "' (see GetServerInfo)");
            }
            if (auto status = checkHeuristic(heuristic, request.heuristic().empty() ? "planner_id" : "heuristic");
                !status.ok())
            {
                return status;
            }
            job.plannerId = heuristic.empty() ? plannerName : plannerName + ":" + heuristic;
            if (!PlannerFactory::isKnown(job.plannerId))
            {
                return invalidField(request.heuristic().empty() ? "planner_id" : "heuristic",
                                    "planner '" + plannerName + "' does not take a heuristic");
            }

            // World and robot.
            switch (request.scene_source_case())
            {
                case v1::PlanRequest::kProblem:
                {
                    problems::ProblemSpec spec;
                    spec.name = request.problem().name();
                    if (request.problem().dimension() != 0)
                    {
                        spec.dimension = request.problem().dimension();
                    }
                    if (request.problem().instance() != 0)
                    {
                        spec.instance = request.problem().instance();
                    }
                    const auto names = problems::builtinProblemNames();
                    if (std::find(names.begin(), names.end(), spec.name) == names.end())
                    {
                        return grpc::Status(grpc::StatusCode::NOT_FOUND,
                                            "problem.name: unknown built-in problem '" + spec.name + "'");
                    }
                    try
                    {
                        job.world = problems_.get(spec);
                    }
                    catch (const std::invalid_argument &error)
                    {
                        return invalidField("problem", error.what());
                    }
                    break;
                }
                case v1::PlanRequest::kSceneId:
                case v1::PlanRequest::kScene:
                {
                    SceneGeometryPtr scene;
                    if (request.scene_source_case() == v1::PlanRequest::kSceneId)
                    {
                        scene = cache_.get(request.scene_id());
                        if (!scene)
                        {
                            return grpc::Status(grpc::StatusCode::NOT_FOUND,
                                                "scene_id: no scene with this id is stored (PutScene it first)");
                        }
                    }
                    else
                    {
                        bool alreadyPresent = false;
                        if (auto status = storeScene(request.scene(), "scene", scene, alreadyPresent); !status.ok())
                        {
                            return status;
                        }
                    }
                    switch (request.robot().kind_case())
                    {
                        case v1::RobotSpec::kPoint:
                            job.world = makePointRobotWorld(scene, request.robot().point());
                            break;
                        case v1::RobotSpec::kBuiltin:
                        {
                            if (request.robot().builtin() != robot::builtinArmName)
                            {
                                return grpc::Status(grpc::StatusCode::NOT_FOUND, "robot.builtin: unknown robot '" +
                                                                                     request.robot().builtin() +
                                                                                     "' (see GetServerInfo)");
                            }
                            // The built-in arm in the client's scene: the URDF world with the arm's own URDF and
                            // its allowed collision pairs, cached like any URDF robot.
                            const std::string worldId = scene->id() + "/" + robot::builtinArmName;
                            if (auto world = urdfWorlds_.get(worldId))
                            {
                                job.world = std::move(world);
                                break;
                            }
                            try
                            {
                                robot::ChainOptions options;
                                options.allowedCollisions = robot::builtinArmAllowedCollisions();
                                auto world = makeUrdfRobotWorld(
                                    scene, robot::KinematicChain::fromUrdf(robot::builtinArmUrdf(), options),
                                    robot::builtinArmName);
                                job.world = urdfWorlds_.put(worldId, world, scene->sizeBytes() + 65536u).first;
                            }
                            catch (const std::invalid_argument &error)
                            {
                                return grpc::Status(
                                    grpc::StatusCode::INVALID_ARGUMENT,
                                    std::string("scene: cannot be used with the built-in arm: ") + error.what());
                            }
                            break;
                        }
                        case v1::RobotSpec::kUrdf:
                        {
                            const std::string &urdf = request.robot().urdf();
                            const std::string urdfHash = scene::sha256Hex(urdf);
                            const std::string worldId = scene->id() + "/" + urdfHash;
                            if (auto world = urdfWorlds_.get(worldId))
                            {
                                job.world = std::move(world);
                                break;
                            }
                            try
                            {
                                auto world = makeUrdfRobotWorld(scene, parseRequestUrdf(urdf), urdfHash);
                                // The library geometry repeats the scene's, and the chain is a few times its text.
                                job.world = urdfWorlds_.put(worldId, world, scene->sizeBytes() + 4 * urdf.size()).first;
                            }
                            catch (const UrdfRejected &error)
                            {
                                return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, error.what());
                            }
                            catch (const std::invalid_argument &error)
                            {
                                return grpc::Status(
                                    grpc::StatusCode::INVALID_ARGUMENT,
                                    std::string("scene: cannot be used with a URDF robot: ") + error.what());
                            }
                            break;
                        }
                        case v1::RobotSpec::KIND_NOT_SET:
                            return invalidField("robot", "is required with scene_id or scene");
                    }
                    break;
                }
                case v1::PlanRequest::SCENE_SOURCE_NOT_SET:
                    return invalidField("scene_source", "one of scene_id, scene or problem is required");
            }

            // Start and goals, in the robot's joint order.
            const auto &jointNames = job.world->jointNames();
            if (request.start_state().positions_size() != 0 || request.start_state().names_size() != 0)
            {
                std::vector<double> start;
                if (auto status = mapJointState(request.start_state(), jointNames, "start_state", start); !status.ok())
                {
                    return status;
                }
                job.start = std::move(start);
            }
            else if (!job.world->hasDefaultQuery())
            {
                return invalidField("start_state", "is required for this world");
            }
            for (int i = 0; i < request.goals_size(); ++i)
            {
                const auto &goal = request.goals(i);
                const std::string field = "goals[" + std::to_string(i) + "]";
                GoalSpec spec;
                if (goal.has_joint_configuration())
                {
                    if (auto status = mapJointState(goal.joint_configuration(), jointNames,
                                                    field + ".joint_configuration", spec.center);
                        !status.ok())
                    {
                        return status;
                    }
                }
                else
                {
                    if (auto status = mapJointState(goal.joint_region().center(), jointNames,
                                                    field + ".joint_region.center", spec.center);
                        !status.ok())
                    {
                        return status;
                    }
                    spec.tolerance = goal.joint_region().tolerance();
                }
                if (goal.has_approach())
                {
                    if (auto status =
                            resolveLinearMotion(goal.approach(), field + ".approach", *job.world, spec.approach);
                        !status.ok())
                    {
                        return status;
                    }
                }
                job.goals.push_back(std::move(spec));
            }
            if (job.goals.empty() && !job.world->hasDefaultQuery())
            {
                return invalidField("goals", "is empty; give at least one goal");
            }
            if (request.has_start_retreat())
            {
                if (auto status =
                        resolveLinearMotion(request.start_retreat(), "start_retreat", *job.world, job.startRetreat);
                    !status.ok())
                {
                    return status;
                }
            }
            return grpc::Status::OK;
        }

        grpc::ServerWriteReactor<v1::PlanUpdate> *PlanningService::Plan(grpc::CallbackServerContext *context,
                                                                        const v1::PlanRequest *request)
        {
            const auto received = SteadyClock::now();
            const auto receivedUnixNanos = unixNanosNow();
            auto refuse = [&](const grpc::Status &status, const std::string &planner)
            {
                metrics_.countPlanRequest(planner, statusCodeName(status.error_code()));
                spdlog::info("plan request_id={} outcome={} message=\"{}\"",
                             request->request_id().empty() ? "-" : request->request_id().substr(0, 128),
                             statusCodeName(status.error_code()), status.error_message());
                return new RefusedPlan(status);
            };

            if (draining_)
            {
                return refuse(grpc::Status(grpc::StatusCode::UNAVAILABLE, "server is shutting down"), "none");
            }
            if (auto status = validatePlanRequest(*request, settings_.limits); !status.ok())
            {
                return refuse(status, "none");
            }
            PlanJob job;
            if (auto status = resolve(*request, job); !status.ok())
            {
                return refuse(status, "none");
            }
            job.request = *request;
            job.received = received;
            job.receivedUnixNanos = receivedUnixNanos;
            job.deadline = received + std::chrono::duration_cast<SteadyClock::duration>(
                                          std::chrono::duration<double>(request->allowed_planning_time()));
            // A client deadline earlier than the budget ends planning a little before it, so that the best path
            // so far could still be sent; gRPC cancels the call at the deadline itself.
            const auto clientDeadline = context->deadline();
            if (clientDeadline != std::chrono::system_clock::time_point::max())
            {
                const auto remaining = clientDeadline - std::chrono::system_clock::now();
                const auto margin = std::chrono::milliseconds(5);
                job.deadline = std::min(
                    job.deadline, received + std::chrono::duration_cast<SteadyClock::duration>(remaining - margin));
            }

            auto session = std::make_shared<PlanSession>(std::move(job));
            {
                std::lock_guard<std::mutex> lock(sessionsMutex_);
                sessions_.insert(session);
            }
            auto *stream = new PlanStream(*this, session);
            if (!stream->admit())
            {
                std::string base, heuristic;
                splitPlannerId(session->job().plannerId, base, heuristic);
                metrics_.countPlanRequest(base, "RESOURCE_EXHAUSTED");
                spdlog::info("plan request_id={} outcome=RESOURCE_EXHAUSTED",
                             request->request_id().empty() ? "-" : request->request_id());
            }
            return stream;
        }

        void PlanningService::streamDone(const PlanSessionPtr &session)
        {
            std::lock_guard<std::mutex> lock(sessionsMutex_);
            sessions_.erase(session);
        }

        void PlanningService::cancelAll(CancelReason reason)
        {
            std::lock_guard<std::mutex> lock(sessionsMutex_);
            for (const auto &session : sessions_)
            {
                session->cancel(reason);
            }
            evaluations_.cancelAll();
        }

        std::size_t PlanningService::activeStreams() const
        {
            std::lock_guard<std::mutex> lock(sessionsMutex_);
            return sessions_.size() + evaluations_.active();
        }
    }  // namespace server
}  // namespace gitstar
