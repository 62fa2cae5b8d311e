#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "gitstar/client/ConnectionOptions.h"
#include "gitstar/planner/rgp/Evaluator.h"

namespace gitstar
{
    class Client;

    namespace rgp
    {
        /** Thrown by RemoteEvaluator::evaluate() when a batch cannot be completed: no server completed a job
            for the give-up time, or every server refused a job as invalid. Never a silently wrong fitness. */
        class RemoteEvaluationError : public std::runtime_error
        {
        public:
            using std::runtime_error::runtime_error;
        };

        /** Runs evaluation jobs on a fleet of gitstar-servers through their Evaluate RPC (docs/training.md).

            Each job is one call. Calls are spread over the servers, least outstanding first, with at most
            `slots` calls in flight per server. A call that fails (UNAVAILABLE, a deadline of
            deadlineOverheadSeconds + deadlineSlack × runs × budget, any other transport or server error, or an
            answer that does not match the job) is retried, on another server when one is free. RESOURCE_EXHAUSTED
            sends the job elsewhere; the server then gets no more calls than it was running for us (for 2 s), or
            none for busyRestSeconds if it was full with other clients' work. After failuresBeforeDown consecutive
           failures a server is down; it is tried again (one probing call) after retryDelay, which doubles up to
            maxRetryDelay while it keeps failing. So a lost server never loses a generation: its jobs are rerun
            elsewhere. If no server completes a job for giveUpAfter seconds, evaluate() throws
            RemoteEvaluationError.

            Outcomes are exactly those of LocalEvaluator: the server runs the job with rgp::runJob and this class
            summarises the returned runs with PerformanceMetrics::fromRuns(); a job that ran but failed, or whose
            heuristic the server rejects, is an outcome with ok = false (the trainer's failure penalty). Other
            refusals (unknown problem, budget over a server's --max-budget) are tried on the other servers, and
            throw if every server refuses. */
        class RemoteEvaluator : public Evaluator
        {
        public:
            struct Options
            {
                /** gRPC targets, e.g. "10.0.0.5:50051" or "dns:///gitstar-server-headless:50051" (spread over
                    every address the name resolves to, with round_robin). */
                std::vector<std::string> servers;
                /** TLS, mutual TLS and token for every server (the fleet's, see docs/deploy.md). The load-balancing
                    policy is always round_robin. */
                ConnectionOptions connection;
                /** Calls in flight per server; 0 asks each server (GetServerInfo.workers, 1 if it cannot say). */
                std::size_t slots{0u};
                double deadlineSlack{3.0};
                double deadlineOverheadSeconds{10.0};
                std::size_t failuresBeforeDown{2u};
                double retryDelaySeconds{1.0};
                double maxRetryDelaySeconds{30.0};
                /** How long a server that answered RESOURCE_EXHAUSTED gets no new call. */
                double busyRestSeconds{0.2};
                double giveUpAfterSeconds{600.0};
                /** Told about servers going down and coming back, and about retries; may be empty. */
                std::function<void(const std::string &)> log;
            };

            /** What happened on one server so far. */
            struct ServerStatistics
            {
                std::string address;
                std::size_t slots{0u};
                std::size_t completed{0u};
                std::size_t failed{0u};
                std::size_t busy{0u};
                bool down{false};
            };

            /** Throws std::invalid_argument without servers and ConnectionError for bad connection options. Asks
                servers for their worker counts if slots is 0. */
            explicit RemoteEvaluator(Options options);
            ~RemoteEvaluator() override;

            /** Throws RemoteEvaluationError as described above; otherwise one outcome per job, in job order. */
            std::vector<EvaluationOutcome> evaluate(const std::vector<EvaluationJob> &jobs) override;

            std::string describe() const override;

            std::vector<ServerStatistics> statistics() const;

            /** Splits "a,b , c" into addresses; throws std::invalid_argument for an empty item. */
            static std::vector<std::string> parseServers(const std::string &text);

        private:
            struct Server;
            class Batch;

            Options options_;
            mutable std::mutex mutex_;
            std::vector<std::unique_ptr<Server>> servers_;
        };
    }  // namespace rgp
}  // namespace gitstar
