#include "gitstar/server/EvaluationCalls.h"

#include <chrono>
#include <cmath>
#include <mutex>
#include <sstream>

#include <spdlog/spdlog.h>

#include "gitstar/planner/bench/PlannerFactory.h"
#include "gitstar/planner/heuristic/Builtins.h"
#include "gitstar/server/PlanningService.h"
#include "gitstar/server/StatusNames.h"
#include "gitstar/server/Validation.h"

namespace gitstar
{
    namespace server
    {
        namespace
        {
            std::string logId(const v1::EvaluateRequest &request)
            {
                return request.request_id().empty() ? "-" : request.request_id().substr(0, 128);
            }

            /** The work a pool thread does for one call. It outlives neither the call's answer nor the call: once
                the call is done (detach), finish() no longer touches it. */
            class EvaluationTask : public PoolTask
            {
            public:
                EvaluationTask(rgp::PreparedJob job, EvaluationCalls::Call *call, v1::EvaluateResponse *response,
                               Metrics &metrics)
                    : job_(std::move(job)), call_(call), response_(response), metrics_(metrics)
                {
                }

                void run() override;

                void cancel() { cancelled_ = true; }

                /** Answers the call with status (and, if OK, with the response filled by fill) unless it was
                    answered already or is gone. Returns whether this call answered it. */
                template <typename Fill>
                bool finish(const grpc::Status &status, Fill fill);

                void detach()
                {
                    std::lock_guard<std::recursive_mutex> lock(mutex_);
                    call_ = nullptr;
                }

            private:
                rgp::PreparedJob job_;
                std::atomic<bool> cancelled_{false};
                // Recursive because gRPC may, in principle, run OnDone (which detaches) inline from Finish.
                std::recursive_mutex mutex_;
                EvaluationCalls::Call *call_;
                v1::EvaluateResponse *response_;
                Metrics &metrics_;
                bool finished_{false};
            };
        }  // namespace

        /** One Evaluate call, owned by gRPC until OnDone. */
        class EvaluationCalls::Call : public grpc::ServerUnaryReactor
        {
        public:
            Call(EvaluationCalls &owner, std::string requestId) : owner_(owner), requestId_(std::move(requestId)) {}

            void setTask(std::shared_ptr<EvaluationTask> task) { task_ = std::move(task); }
            const std::shared_ptr<EvaluationTask> &task() const { return task_; }

            void OnCancel() override
            {
                task_->cancel();
                // A job still in the queue will never run, so nobody else would answer.
                if (owner_.pool_.withdrawTask(task_))
                {
                    task_->finish(grpc::Status(grpc::StatusCode::CANCELLED, "cancelled before the evaluation started"),
                                  [](v1::EvaluateResponse &) {});
                }
            }

            void OnDone() override
            {
                task_->detach();
                owner_.callDone(this);
                delete this;
            }

            const std::string &requestId() const { return requestId_; }

        private:
            EvaluationCalls &owner_;
            std::string requestId_;
            std::shared_ptr<EvaluationTask> task_;
        };

        namespace
        {
            template <typename Fill>
            bool EvaluationTask::finish(const grpc::Status &status, Fill fill)
            {
                std::lock_guard<std::recursive_mutex> lock(mutex_);
                if (finished_ || call_ == nullptr)
                {
                    return false;
                }
                finished_ = true;
                if (status.ok())
                {
                    fill(*response_);
                }
                metrics_.countEvaluation(statusCodeName(status.error_code()));
                call_->Finish(status);
                return true;
            }

            void EvaluationTask::run()
            {
                if (cancelled_)
                {
                    finish(grpc::Status(grpc::StatusCode::CANCELLED, "cancelled before the evaluation started"),
                           [](v1::EvaluateResponse &) {});
                    return;
                }
                const auto started = std::chrono::steady_clock::now();
                std::vector<bench::RunResult> runs;
                std::string error;
                try
                {
                    const bench::Runner runner;
                    runs = rgp::runJob(runner, job_, [this] { return cancelled_.load(std::memory_order_relaxed); });
                }
                catch (const std::exception &thrown)
                {
                    error = thrown.what();
                }
                catch (...)
                {
                    error = "unknown error while running the job";
                }
                const double seconds =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
                metrics_.countEvaluationRuns(static_cast<double>(runs.size()));
                if (cancelled_)
                {
                    finish(grpc::Status(grpc::StatusCode::CANCELLED, "the evaluation was cancelled"),
                           [](v1::EvaluateResponse &) {});
                    return;
                }
                finish(grpc::Status::OK,
                       [&](v1::EvaluateResponse &response)
                       {
                           response.set_seconds(seconds);
                           if (!error.empty())
                           {
                               response.set_ok(false);
                               response.set_error(error);
                               return;
                           }
                           response.set_ok(true);
                           for (const bench::RunResult &run : runs)
                           {
                               v1::EvaluationRun *out = response.add_runs();
                               out->set_seed(run.seed);
                               out->set_success(run.success);
                               out->set_initial_time(run.initialTime);
                               out->set_initial_cost(run.initialCost);
                               out->set_final_cost(run.finalCost);
                               out->set_collision_checks(run.collisionChecks);
                           }
                           const rgp::PerformanceMetrics metrics = rgp::PerformanceMetrics::fromRuns(runs);
                           for (const rgp::Metric metric : rgp::kAllMetrics)
                           {
                               response.add_metrics(metrics[metric]);
                               response.add_metric_names(rgp::metricName(metric));
                           }
                       });
            }
        }  // namespace

        grpc::Status resolveEvaluateRequest(const v1::EvaluateRequest &request, const EvaluationLimits &limits,
                                            rgp::EvaluationJob &job)
        {
            if (request.request_id().size() > limits.maxRequestIdBytes)
            {
                return invalidField("request_id",
                                    "is longer than " + std::to_string(limits.maxRequestIdBytes) + " bytes");
            }
            // Planner and heuristic.
            if (request.planner().empty())
            {
                return invalidField("planner", "is required (e.g. eitstar or gitstar)");
            }
            if (request.planner().find(':') != std::string::npos)
            {
                return invalidField("planner", "give the heuristic in the heuristic field, not after ':'");
            }
            if (!PlannerFactory::isKnown(request.planner()))
            {
                return grpc::Status(
                    grpc::StatusCode::NOT_FOUND,
                    "planner: unknown planner '" + request.planner().substr(0, 64) + "' (see GetServerInfo)");
            }
            if (request.heuristic().size() > limits.maxHeuristicBytes)
            {
                return invalidField("heuristic",
                                    "is longer than " + std::to_string(limits.maxHeuristicBytes) + " bytes");
            }
            if (auto status = checkHeuristic(request.heuristic(), "heuristic"); !status.ok())
            {
                return status;
            }
            job.planner = request.planner();
            // A built-in name is sent as its text, which is what the job's planner name must carry.
            const auto builtin = heuristic::builtinHeuristicText(request.heuristic());
            job.heuristic = request.heuristic().empty() ? std::string{} : builtin ? *builtin : request.heuristic();
            if (!job.heuristic.empty() && !PlannerFactory::isKnown(rgp::plannerNameFor(job)))
            {
                return invalidField("heuristic", "planner '" + job.planner + "' does not take a heuristic");
            }

            // Problem.
            const v1::EvaluationProblem &problem = request.problem();
            if (problem.name().empty())
            {
                return invalidField("problem.name", "is required (see GetServerInfo.problems)");
            }
            const auto names = problems::builtinProblemNames();
            if (std::find(names.begin(), names.end(), problem.name()) == names.end())
            {
                return grpc::Status(grpc::StatusCode::NOT_FOUND,
                                    "problem.name: unknown built-in problem '" + problem.name().substr(0, 64) + "'");
            }
            job.problem.spec.name = problem.name();
            if (problem.dimension() != 0u)
            {
                if (problem.dimension() < 2u || problem.dimension() > 64u)
                {
                    return invalidField("problem.dimension", "must be between 2 and 64 (0 means 4)");
                }
                job.problem.spec.dimension = problem.dimension();
            }
            if (problem.instance() != 0u)
            {
                if (problem.instance() > 1000u)
                {
                    return invalidField("problem.instance", "must be between 1 and 1000 (0 means 1)");
                }
                job.problem.spec.instance = problem.instance();
            }
            if (problem.resolution() != 0.0)
            {
                if (!std::isfinite(problem.resolution()) || problem.resolution() <= 0.0 || problem.resolution() >= 1.0)
                {
                    return invalidField("problem.resolution", "must be a number in (0, 1) (0 means the default)");
                }
                job.problem.spec.resolution = problem.resolution();
            }
            if (problem.label().size() > limits.maxRequestIdBytes)
            {
                return invalidField("problem.label",
                                    "is longer than " + std::to_string(limits.maxRequestIdBytes) + " bytes");
            }
            job.problem.label = problem.label();

            // Budget and seeds.
            if (!std::isfinite(request.budget_seconds()) || request.budget_seconds() <= 0.0)
            {
                return invalidField("budget_seconds", "must be a finite number of seconds > 0");
            }
            if (request.budget_seconds() > limits.maxBudget)
            {
                std::ostringstream message;
                message << request.budget_seconds() << " s is more than this server's maximum of " << limits.maxBudget
                        << " s (--max-budget)";
                return invalidField("budget_seconds", message.str());
            }
            job.problem.budget = request.budget_seconds();
            switch (request.clock())
            {
                case v1::EVALUATION_CLOCK_WALL:
                    job.clock = bench::ClockKind::Wall;
                    break;
                case v1::EVALUATION_CLOCK_PLANNER_CPU:
                    job.clock = bench::ClockKind::PlannerCpu;
                    break;
                default:
                    return invalidField("clock", "is " + std::to_string(request.clock()) +
                                                     "; use EVALUATION_CLOCK_WALL or EVALUATION_CLOCK_PLANNER_CPU");
            }
            if (request.seeds_size() == 0)
            {
                return invalidField("seeds", "is empty; give one seed per run");
            }
            if (static_cast<std::size_t>(request.seeds_size()) > limits.maxRuns)
            {
                return invalidField("seeds", std::to_string(request.seeds_size()) +
                                                 " runs is more than this server's maximum of " +
                                                 std::to_string(limits.maxRuns) + " (--max-evaluation-runs)");
            }
            job.seeds.assign(request.seeds().begin(), request.seeds().end());
            return grpc::Status::OK;
        }

        EvaluationCalls::EvaluationCalls(EvaluationLimits limits, WorkerPool &pool, Metrics &metrics)
            : limits_(limits), pool_(pool), metrics_(metrics)
        {
        }

        EvaluationCalls::~EvaluationCalls() = default;

        grpc::ServerUnaryReactor *EvaluationCalls::start(grpc::CallbackServerContext *context,
                                                         const v1::EvaluateRequest *request,
                                                         v1::EvaluateResponse *response)
        {
            auto refuse = [&](const grpc::Status &status)
            {
                metrics_.countEvaluation(statusCodeName(status.error_code()));
                spdlog::info("evaluate request_id={} outcome={} message=\"{}\"", logId(*request),
                             statusCodeName(status.error_code()), status.error_message());
                auto *reactor = context->DefaultReactor();
                reactor->Finish(status);
                return reactor;
            };
            if (draining_)
            {
                return refuse(grpc::Status(grpc::StatusCode::UNAVAILABLE, "server is shutting down"));
            }
            rgp::EvaluationJob job;
            if (auto status = resolveEvaluateRequest(*request, limits_, job); !status.ok())
            {
                return refuse(status);
            }
            rgp::PreparedJob prepared;
            try
            {
                prepared = rgp::prepareJob(job, problems_);
            }
            catch (const std::invalid_argument &error)
            {
                return refuse(invalidField("problem", error.what()));
            }

            spdlog::debug("evaluate request_id={} planner={} problem={} runs={} budget={}", logId(*request),
                          job.planner, job.problem.label.empty() ? job.problem.spec.name : job.problem.label,
                          job.seeds.size(), job.problem.budget);
            auto *call = new Call(*this, logId(*request));
            auto task = std::make_shared<EvaluationTask>(std::move(prepared), call, response, metrics_);
            call->setTask(task);
            {
                std::lock_guard<std::mutex> lock(callsMutex_);
                calls_.insert(call);
            }
            // From here on a worker may answer the call and gRPC may delete it: only task is used below.
            if (!pool_.trySubmitTask(task))
            {
                std::ostringstream message;
                message << "admission queue is full (" << pool_.workers() << " workers busy, "
                        << pool_.queueDepthLimit() << " waiting); retry later or on another server";
                spdlog::info("evaluate request_id={} outcome=RESOURCE_EXHAUSTED", logId(*request));
                task->finish(grpc::Status(grpc::StatusCode::RESOURCE_EXHAUSTED, message.str()),
                             [](v1::EvaluateResponse &) {});
            }
            return call;
        }

        void EvaluationCalls::callDone(Call *call)
        {
            std::lock_guard<std::mutex> lock(callsMutex_);
            calls_.erase(call);
        }

        void EvaluationCalls::cancelAll()
        {
            std::lock_guard<std::mutex> lock(callsMutex_);
            for (Call *call : calls_)
            {
                call->task()->cancel();
            }
        }

        std::size_t EvaluationCalls::active() const
        {
            std::lock_guard<std::mutex> lock(callsMutex_);
            return calls_.size();
        }
    }  // namespace server
}  // namespace gitstar
