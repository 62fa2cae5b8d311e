#pragma once

#include <atomic>
#include <cstddef>
#include <mutex>
#include <set>

#include <grpcpp/grpcpp.h>

#include "gitstar/planner/rgp/JobExecution.h"
#include "gitstar/server/Metrics.h"
#include "gitstar/server/WorkerPool.h"
#include "gitstar/v1/evaluation.pb.h"

namespace gitstar
{
    namespace server
    {
        /** Bounds on what one Evaluate call may ask for. */
        struct EvaluationLimits
        {
            /** Largest budget_seconds (the server's --max-budget). */
            double maxBudget{60.0};
            /** Most seeds in one call (--max-evaluation-runs). */
            std::size_t maxRuns{100u};
            std::size_t maxRequestIdBytes{128u};
            std::size_t maxHeuristicBytes{64u << 10};
        };

        /** Checks every field of an Evaluate request and turns it into the trainer's job. Returns OK, NOT_FOUND
            for an unknown planner or problem, or INVALID_ARGUMENT whose message starts with the field, e.g.
            "heuristic: ... (column 7: ...)" or "seeds: 500 runs is more than this server's maximum of 100". */
        grpc::Status resolveEvaluateRequest(const v1::EvaluateRequest &request, const EvaluationLimits &limits,
                                            rgp::EvaluationJob &job);

        /** Serves the Evaluate RPC. A call is resolved and its problem built on the gRPC thread, then queued on the
            planning worker pool like a plan (RESOURCE_EXHAUSTED when the admission queue is full, so that the
            trainer tries another server); a worker runs the seeds one after the other with rgp::runJob, the same
            code the trainer's local evaluator runs, and the answer carries every run and the ten metrics. A client
            cancel or deadline takes a queued job out of the queue, or stops the running one within a poll. */
        class EvaluationCalls
        {
        public:
            EvaluationCalls(EvaluationLimits limits, WorkerPool &pool, Metrics &metrics);
            ~EvaluationCalls();

            EvaluationCalls(const EvaluationCalls &) = delete;
            EvaluationCalls &operator=(const EvaluationCalls &) = delete;

            grpc::ServerUnaryReactor *start(grpc::CallbackServerContext *context, const v1::EvaluateRequest *request,
                                            v1::EvaluateResponse *response);

            /** From now on, new calls are refused with UNAVAILABLE. */
            void beginDrain() { draining_ = true; }

            /** Stops every queued or running evaluation; each answers CANCELLED. */
            void cancelAll();

            /** Calls gRPC has not finished with yet. */
            std::size_t active() const;

            class Call;

        private:
            friend class Call;
            void callDone(Call *call);

            EvaluationLimits limits_;
            WorkerPool &pool_;
            Metrics &metrics_;
            rgp::ProblemCache problems_;
            std::atomic<bool> draining_{false};
            mutable std::mutex callsMutex_;
            std::set<Call *> calls_;
        };
    }  // namespace server
}  // namespace gitstar
