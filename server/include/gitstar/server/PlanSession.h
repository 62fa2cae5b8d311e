#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "gitstar/planner/scene/SceneFile.h"
#include "gitstar/server/PlanningWorld.h"
#include "gitstar/v1/planning.pb.h"

namespace gitstar
{
    namespace server
    {
        using SteadyClock = std::chrono::steady_clock;

        /** Why a plan was told to stop before its budget ran out. */
        enum class CancelReason : int
        {
            None = 0,
            /** The client cancelled or its deadline passed. */
            Client = 1,
            /** The server is draining. */
            Shutdown = 2,
        };

        /** One goal, mapped onto the robot's joint order: a configuration, or a ball around it. */
        struct GoalSpec
        {
            std::vector<double> center;
            double tolerance{0.0};
            /** The request's approach, whose link the robot is known to have; it ends at center. */
            std::optional<scene::LinearMotionSpec> approach;
        };

        /** A validated, resolved request: what a worker needs and nothing it has to look up. */
        struct PlanJob
        {
            v1::PlanRequest request;
            PlanningWorldPtr world;
            /** Planner name as PlannerFactory takes it, heuristic suffix included. */
            std::string plannerId;
            /** The request's start in joint order; empty means the world's own. */
            std::optional<std::vector<double>> start;
            /** The request's goals in joint order; empty means the world's own. */
            std::vector<GoalSpec> goals;
            /** The request's start_retreat, whose link the robot is known to have. */
            std::optional<scene::LinearMotionSpec> startRetreat;
            SteadyClock::time_point received;
            std::int64_t receivedUnixNanos{0};
            /** When the whole request must be done: received + budget, or earlier for a client deadline. */
            SteadyClock::time_point deadline;
        };

        /** Where a session's updates go: the gRPC stream, in the server. */
        class UpdateSink
        {
        public:
            virtual ~UpdateSink() = default;
            /** Must not block: called on the planner thread. */
            virtual void deliver(v1::PlanUpdate update, bool isFinal) = 0;
        };

        /** What the RPC and the worker share for one plan: the job, the cancel flag, and a link to the stream
            that the stream cuts when gRPC is done with it. Either side may outlive the other. */
        class PlanSession
        {
        public:
            explicit PlanSession(PlanJob job) : job_(std::move(job)) {}

            const PlanJob &job() const { return job_; }

            /** Asks the plan to stop. The first reason wins. */
            void cancel(CancelReason reason)
            {
                int expected = 0;
                cancel_.compare_exchange_strong(expected, static_cast<int>(reason));
            }

            bool cancelled() const { return cancel_.load(std::memory_order_relaxed) != 0; }

            CancelReason cancelReason() const { return static_cast<CancelReason>(cancel_.load()); }

            /** Forwards an update to the stream if it is still attached. */
            void publish(v1::PlanUpdate update, bool isFinal)
            {
                std::lock_guard<std::mutex> lock(sinkMutex_);
                if (sink_ != nullptr)
                {
                    sink_->deliver(std::move(update), isFinal);
                }
            }

            void attach(UpdateSink *sink)
            {
                std::lock_guard<std::mutex> lock(sinkMutex_);
                sink_ = sink;
            }

            /** Held while the plan's state is reported (queued by the RPC, started by a worker, withdrawn by the
                RPC), so that observers on different threads report those states in the order they happened. */
            std::unique_lock<std::mutex> lockStateReports() { return std::unique_lock<std::mutex>(stateReports_); }

            /** After this returns, publish() never touches the sink again. */
            void detach()
            {
                std::lock_guard<std::mutex> lock(sinkMutex_);
                sink_ = nullptr;
            }

        private:
            PlanJob job_;
            std::atomic<int> cancel_{0};
            std::mutex sinkMutex_;
            UpdateSink *sink_{nullptr};
            std::mutex stateReports_;
        };

        using PlanSessionPtr = std::shared_ptr<PlanSession>;
    }  // namespace server
}  // namespace gitstar
