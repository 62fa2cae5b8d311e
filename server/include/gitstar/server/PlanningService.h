#pragma once

#include <atomic>
#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "gitstar/planner/problems/Problem.h"
#include "gitstar/server/EvaluationCalls.h"
#include "gitstar/server/LruByteCache.h"
#include "gitstar/server/Metrics.h"
#include "gitstar/server/PlanQueueObserver.h"
#include "gitstar/server/PlanSession.h"
#include "gitstar/server/SceneGeometry.h"
#include "gitstar/server/UrdfRobotWorld.h"
#include "gitstar/server/Validation.h"
#include "gitstar/server/WorkerPool.h"
#include "gitstar/v1/service.grpc.pb.h"

namespace gitstar
{
    namespace server
    {
        using SceneCache = LruByteCache<SceneGeometry>;

        /** What the service reports about itself and needs to resolve requests. */
        struct ServiceSettings
        {
            RequestLimits limits;
            std::string defaultPlanner;
            std::size_t maxMessageBytes{4u << 20};
            /** Most runs (seeds) one Evaluate call may ask for; its budget is bounded by limits.maxBudget. */
            std::size_t maxEvaluationRuns{100u};
        };

        /** Built-in problems by (name, dimension, instance), built once and shared by every request. */
        class ProblemCatalog
        {
        public:
            /** Throws std::invalid_argument (from makeProblem) for a bad spec. */
            PlanningWorldPtr get(const problems::ProblemSpec &spec);

        private:
            std::mutex mutex_;
            std::map<std::string, PlanningWorldPtr> worlds_;
        };

        /** The gitstar.v1.PlanningService on gRPC's callback API. Reactions only validate, look up and queue;
            planning happens on the worker pool, and updates travel back through each stream's latest-wins slot. */
        class PlanningService final : public v1::PlanningService::CallbackService
        {
        public:
            /** queueObserver (optional, e.g. the DDS mirror) must outlive the service. */
            PlanningService(ServiceSettings settings, WorkerPool &pool, SceneCache &cache, Metrics &metrics,
                            PlanQueueObserver *queueObserver = nullptr);

            grpc::ServerUnaryReactor *PutScene(grpc::CallbackServerContext *context, const v1::Scene *request,
                                               v1::SceneRef *response) override;
            grpc::ServerUnaryReactor *GetScene(grpc::CallbackServerContext *context, const v1::GetSceneRequest *request,
                                               v1::Scene *response) override;
            grpc::ServerUnaryReactor *ListScenes(grpc::CallbackServerContext *context,
                                                 const v1::ListScenesRequest *request,
                                                 v1::ListScenesResponse *response) override;
            grpc::ServerUnaryReactor *DeleteScene(grpc::CallbackServerContext *context,
                                                  const v1::DeleteSceneRequest *request,
                                                  v1::DeleteSceneResponse *response) override;
            grpc::ServerWriteReactor<v1::PlanUpdate> *Plan(grpc::CallbackServerContext *context,
                                                           const v1::PlanRequest *request) override;
            grpc::ServerUnaryReactor *GetServerInfo(grpc::CallbackServerContext *context,
                                                    const v1::GetServerInfoRequest *request,
                                                    v1::ServerInfo *response) override;
            grpc::ServerUnaryReactor *Evaluate(grpc::CallbackServerContext *context, const v1::EvaluateRequest *request,
                                               v1::EvaluateResponse *response) override;

            /** From now on, new plans and evaluations are refused with UNAVAILABLE. */
            void beginDrain()
            {
                draining_ = true;
                evaluations_.beginDrain();
            }

            /** Tells every running or queued plan to stop; each still gets its FINAL update. */
            void cancelAll(CancelReason reason);

            /** Plan streams and Evaluate calls gRPC has not finished with yet. */
            std::size_t activeStreams() const;

            /** Resolves a validated request into a job, or returns the status to refuse it with. Public for tests. */
            grpc::Status resolve(const v1::PlanRequest &request, PlanJob &job);

            /** Called by a stream when gRPC is done with it. */
            void streamDone(const PlanSessionPtr &session);

            Metrics &metrics() { return metrics_; }
            WorkerPool &pool() { return pool_; }
            /** nullptr when nothing watches the queue. */
            PlanQueueObserver *queueObserver() { return queueObserver_; }

        private:
            grpc::Status storeScene(const v1::Scene &scene, const std::string &field, SceneGeometryPtr &stored,
                                    bool &alreadyPresent);

            ServiceSettings settings_;
            WorkerPool &pool_;
            SceneCache &cache_;
            Metrics &metrics_;
            PlanQueueObserver *queueObserver_;
            ProblemCatalog problems_;
            /** Parsed URDF robots with their scene's library geometry: 64 MiB beyond the scene cache. */
            UrdfWorldCache urdfWorlds_{std::size_t{64} << 20u};
            EvaluationCalls evaluations_;
            std::atomic<bool> draining_{false};
            mutable std::mutex sessionsMutex_;
            std::set<PlanSessionPtr> sessions_;
        };

        /** The planner used when a request names none: gitstar if the factory knows it, else eitstar, else
            rrtconnect. */
        std::string defaultPlannerName();

        /** Checks a heuristic given by name or as expression text; never reads files. */
        grpc::Status checkHeuristic(const std::string &heuristic, const std::string &field);

        /** Names of the heuristics the server offers by name. */
        std::vector<std::string> heuristicNames();
    }  // namespace server
}  // namespace gitstar
