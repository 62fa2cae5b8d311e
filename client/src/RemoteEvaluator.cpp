#include "gitstar/client/RemoteEvaluator.h"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <sstream>
#include <thread>

#include <grpcpp/grpcpp.h>

#include "gitstar/client/Client.h"
#include "gitstar/planner/rgp/JobExecution.h"

namespace gitstar
{
    namespace rgp
    {
        namespace
        {
            using Clock = std::chrono::steady_clock;

            Clock::duration seconds(double value)
            {
                return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(value));
            }

            std::string secondsText(double value)
            {
                std::ostringstream text;
                text << value << " s";
                return text.str();
            }

            v1::EvaluateRequest requestFor(const EvaluationJob &job, std::size_t index, std::size_t attempt)
            {
                v1::EvaluateRequest request;
                request.set_planner(job.planner);
                request.set_heuristic(job.heuristic);
                v1::EvaluationProblem *problem = request.mutable_problem();
                problem->set_name(job.problem.spec.name);
                problem->set_dimension(job.problem.spec.dimension);
                problem->set_instance(job.problem.spec.instance);
                problem->set_resolution(job.problem.spec.resolution);
                problem->set_label(job.problem.label);
                request.set_budget_seconds(job.problem.budget);
                request.set_clock(job.clock == bench::ClockKind::PlannerCpu ? v1::EVALUATION_CLOCK_PLANNER_CPU
                                                                            : v1::EVALUATION_CLOCK_WALL);
                for (const std::uint32_t seed : job.seeds)
                {
                    request.add_seeds(seed);
                }
                request.set_request_id("rgp-job-" + std::to_string(index) + "-attempt-" + std::to_string(attempt));
                return request;
            }

            /** How a call ended, for the scheduler. */
            enum class CallKind
            {
                Done,     ///< The job has its outcome (ok or not).
                Busy,     ///< RESOURCE_EXHAUSTED: try elsewhere, rest the server.
                Failure,  ///< The server or the connection failed: retry, count against the server.
                Refused,  ///< The server will not run this job: try the other servers.
            };

            struct CallResult
            {
                CallKind kind{CallKind::Failure};
                EvaluationOutcome outcome;
                std::string message;
            };

            bool isRefusal(grpc::StatusCode code)
            {
                switch (code)
                {
                    case grpc::StatusCode::INVALID_ARGUMENT:
                    case grpc::StatusCode::NOT_FOUND:
                    case grpc::StatusCode::FAILED_PRECONDITION:
                    case grpc::StatusCode::OUT_OF_RANGE:
                    case grpc::StatusCode::UNIMPLEMENTED:
                    case grpc::StatusCode::PERMISSION_DENIED:
                    case grpc::StatusCode::UNAUTHENTICATED:
                        return true;
                    default:
                        return false;
                }
            }

            /** The outcome a response stands for, or a Failure if it does not answer the job. */
            CallResult interpret(const EvaluationJob &job, const v1::EvaluateResponse &response)
            {
                CallResult result;
                if (!response.ok())
                {
                    result.kind = CallKind::Done;
                    result.outcome.ok = false;
                    result.outcome.error =
                        response.error().empty() ? "the server could not run the job" : response.error();
                    return result;
                }
                if (static_cast<std::size_t>(response.runs_size()) != job.seeds.size())
                {
                    result.message = "the answer has " + std::to_string(response.runs_size()) + " runs for " +
                                     std::to_string(job.seeds.size()) + " seeds";
                    return result;
                }
                std::vector<bench::RunResult> runs(job.seeds.size());
                const std::string planner = plannerNameFor(job);
                for (std::size_t i = 0u; i < runs.size(); ++i)
                {
                    const v1::EvaluationRun &run = response.runs(static_cast<int>(i));
                    if (run.seed() != job.seeds[i])
                    {
                        result.message = "run " + std::to_string(i) + " of the answer has seed " +
                                         std::to_string(run.seed()) + ", not " + std::to_string(job.seeds[i]);
                        return result;
                    }
                    runs[i].problem = job.problem.label;
                    runs[i].planner = planner;
                    runs[i].seed = run.seed();
                    runs[i].budget = job.problem.budget;
                    runs[i].success = run.success();
                    runs[i].initialTime = run.initial_time();
                    runs[i].initialCost = run.initial_cost();
                    runs[i].finalCost = run.final_cost();
                    runs[i].collisionChecks = run.collision_checks();
                }
                result.kind = CallKind::Done;
                result.outcome.ok = true;
                result.outcome.metrics = PerformanceMetrics::fromRuns(runs);
                return result;
            }
        }  // namespace

        struct RemoteEvaluator::Server
        {
            std::string address;
            std::unique_ptr<Client> client;
            std::size_t slots{1u};
            std::size_t inFlight{0u};
            std::size_t consecutiveFailures{0u};
            bool down{false};
            Clock::time_point downUntil{};
            Clock::time_point busyUntil{};
            /** After a RESOURCE_EXHAUSTED while our own calls were running there: what it took, for a while. */
            std::size_t capacity{0u};
            Clock::time_point capacityUntil{};
            double retryDelay{1.0};
            ServerStatistics statistics;
        };

        /** One evaluate() call: the jobs, their state, and the threads that make the calls. */
        class RemoteEvaluator::Batch
        {
        public:
            Batch(RemoteEvaluator &owner, const std::vector<EvaluationJob> &jobs)
                : owner_(owner),
                  jobs_(jobs),
                  outcomes_(jobs.size()),
                  attempts_(jobs.size(), 0u),
                  lastServer_(jobs.size(), kNoServer),
                  refusals_(jobs.size()),
                  lastProgress_(Clock::now())
            {
                for (std::size_t j = 0u; j < jobs.size(); ++j)
                {
                    pending_.push_back(j);
                    refusals_[j].resize(owner_.servers_.size());
                }
            }

            std::vector<EvaluationOutcome> run()
            {
                std::size_t slots = 0u;
                for (const auto &server : owner_.servers_)
                {
                    slots += server->slots;
                }
                const std::size_t threadCount = std::max<std::size_t>(1u, std::min(slots, jobs_.size()));
                std::vector<std::thread> threads;
                for (std::size_t i = 0u; i < threadCount; ++i)
                {
                    threads.emplace_back([this] { work(); });
                }
                for (std::thread &thread : threads)
                {
                    thread.join();
                }
                if (!fatal_.empty())
                {
                    throw RemoteEvaluationError(fatal_);
                }
                return std::move(outcomes_);
            }

        private:
            static constexpr std::size_t kNoServer = static_cast<std::size_t>(-1);
            /** How long a server's observed capacity limits the calls sent to it. */
            static constexpr double kCapacityMemorySeconds = 2.0;

            struct Choice
            {
                std::size_t job{0u};
                std::size_t server{kNoServer};
            };

            bool available(const Server &server, Clock::time_point now) const
            {
                if (now < server.busyUntil)
                {
                    return false;
                }
                if (server.down)
                {
                    // One probing call once the retry time has come.
                    return now >= server.downUntil && server.inFlight == 0u;
                }
                const std::size_t limit =
                    now < server.capacityUntil ? std::min(server.slots, server.capacity) : server.slots;
                return server.inFlight < limit;
            }

            /** The first pending job that some server can take, and the least loaded such server, preferring
                one that did not just fail the job. Call with the owner's mutex held. */
            Choice choose(Clock::time_point now)
            {
                const auto &servers = owner_.servers_;
                for (std::size_t p = 0u; p < pending_.size(); ++p)
                {
                    const std::size_t job = pending_[p];
                    Choice best;
                    double bestLoad = 0.0;
                    bool bestIsLast = false;
                    for (std::size_t k = 0u; k < servers.size(); ++k)
                    {
                        // Start the scan at a rotating offset so that ties go round robin.
                        const std::size_t s = (k + rotation_) % servers.size();
                        if (!refusedBy(job, s) && available(*servers[s], now))
                        {
                            const double load = static_cast<double>(servers[s]->inFlight) /
                                                static_cast<double>(std::max<std::size_t>(1u, servers[s]->slots));
                            const bool isLast = s == lastServer_[job];
                            if (best.server == kNoServer || (bestIsLast && !isLast) ||
                                (bestIsLast == isLast && load < bestLoad))
                            {
                                best = {job, s};
                                bestLoad = load;
                                bestIsLast = isLast;
                            }
                        }
                    }
                    if (best.server != kNoServer)
                    {
                        pending_.erase(pending_.begin() + static_cast<std::ptrdiff_t>(p));
                        ++rotation_;
                        return best;
                    }
                }
                return {};
            }

            bool refusedBy(std::size_t job, std::size_t server) const { return !refusals_[job][server].empty(); }

            /** When a server that cannot take calls now may take one again. */
            Clock::time_point nextServerTime(Clock::time_point now) const
            {
                Clock::time_point next = now + std::chrono::milliseconds(250);
                for (const auto &server : owner_.servers_)
                {
                    if (server->down && server->downUntil > now)
                    {
                        next = std::min(next, server->downUntil);
                    }
                    if (server->busyUntil > now)
                    {
                        next = std::min(next, server->busyUntil);
                    }
                }
                return next;
            }

            CallResult call(Server &server, std::size_t job, std::size_t attempt)
            {
                const EvaluationJob &spec = jobs_[job];
                const v1::EvaluateRequest request = requestFor(spec, job, attempt);
                const double deadline =
                    owner_.options_.deadlineOverheadSeconds +
                    owner_.options_.deadlineSlack * spec.problem.budget * static_cast<double>(spec.seeds.size());
                v1::EvaluateResponse response;
                const grpc::Status status = server.client->evaluate(request, response, deadline);
                if (status.ok())
                {
                    return interpret(spec, response);
                }
                CallResult result;
                result.message = statusCodeName(status.error_code()) + ": " + status.error_message();
                if (status.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED)
                {
                    result.kind = CallKind::Busy;
                }
                else if (status.error_code() == grpc::StatusCode::INVALID_ARGUMENT &&
                         status.error_message().rfind("heuristic:", 0) == 0)
                {
                    // The job's own fault, as a heuristic that throws locally: the failure penalty.
                    result.kind = CallKind::Done;
                    result.outcome.ok = false;
                    result.outcome.error = status.error_message();
                }
                else if (isRefusal(status.error_code()))
                {
                    result.kind = CallKind::Refused;
                }
                else
                {
                    result.kind = CallKind::Failure;
                }
                return result;
            }

            void say(const std::string &text) const
            {
                if (owner_.options_.log)
                {
                    owner_.options_.log(text);
                }
            }

            std::string describeJob(std::size_t job) const
            {
                const EvaluationJob &spec = jobs_[job];
                return "job " + std::to_string(job) + " (" + spec.planner +
                       (spec.heuristic.empty() ? "" : " '" + spec.heuristic.substr(0, 60) + "'") + " on " +
                       (spec.problem.label.empty() ? spec.problem.spec.name : spec.problem.label) + ")";
            }

            /** Call with the owner's mutex held. */
            void handle(Server &server, std::size_t serverIndex, std::size_t job, CallResult result)
            {
                const Clock::time_point now = Clock::now();
                const RemoteEvaluator::Options &options = owner_.options_;
                switch (result.kind)
                {
                    case CallKind::Done:
                        outcomes_[job] = std::move(result.outcome);
                        lastProgress_ = now;
                        ++server.statistics.completed;
                        server.consecutiveFailures = 0u;
                        server.retryDelay = options.retryDelaySeconds;
                        if (server.down)
                        {
                            server.down = false;
                            server.statistics.down = false;
                            say("server " + server.address + " is back");
                        }
                        return;
                    case CallKind::Busy:
                        ++server.statistics.busy;
                        if (server.inFlight > 0u)
                        {
                            // Full with our own calls: send no more than it runs now, and test again later.
                            server.capacity = server.inFlight;
                            server.capacityUntil = now + seconds(kCapacityMemorySeconds);
                        }
                        else
                        {
                            // Full with other clients' work: leave it alone briefly.
                            server.busyUntil = now + seconds(options.busyRestSeconds);
                        }
                        break;
                    case CallKind::Refused:
                    {
                        refusals_[job][serverIndex] = result.message;
                        bool everyServer = true;
                        for (std::size_t s = 0u; s < owner_.servers_.size(); ++s)
                        {
                            everyServer = everyServer && refusedBy(job, s);
                        }
                        if (everyServer)
                        {
                            std::ostringstream message;
                            message << "every server refused " << describeJob(job) << ":";
                            for (std::size_t s = 0u; s < owner_.servers_.size(); ++s)
                            {
                                message << " " << owner_.servers_[s]->address << ": " << refusals_[job][s] << ";";
                            }
                            message << " check that the servers run this version and that their --max-budget and "
                                       "--max-evaluation-runs allow the job";
                            fatal_ = message.str();
                            return;
                        }
                        break;
                    }
                    case CallKind::Failure:
                        ++server.statistics.failed;
                        ++server.consecutiveFailures;
                        if (server.down || server.consecutiveFailures >= options.failuresBeforeDown)
                        {
                            if (!server.down)
                            {
                                say("server " + server.address + " is down after " +
                                    std::to_string(server.consecutiveFailures) + " failures (" + result.message +
                                    "); retrying it in " + secondsText(server.retryDelay));
                            }
                            server.down = true;
                            server.statistics.down = true;
                            server.downUntil = now + seconds(server.retryDelay);
                            server.retryDelay = std::min(server.retryDelay * 2.0, options.maxRetryDelaySeconds);
                        }
                        lastError_ = server.address + ": " + result.message;
                        say("retrying " + describeJob(job) + " after " + server.address + ": " + result.message);
                        break;
                }
                lastServer_[job] = serverIndex;
                // Retried first: it has waited longest.
                pending_.push_front(job);
            }

            void work()
            {
                std::unique_lock<std::mutex> lock(owner_.mutex_);
                for (;;)
                {
                    if (!fatal_.empty() || (pending_.empty() && inFlight_ == 0u))
                    {
                        wake_.notify_all();
                        return;
                    }
                    const Clock::time_point now = Clock::now();
                    const Choice choice = pending_.empty() ? Choice{} : choose(now);
                    if (choice.server == kNoServer)
                    {
                        if (pending_.empty())
                        {
                            // Calls in flight may still put their jobs back.
                            wake_.wait(lock);
                            continue;
                        }
                        const auto giveUp = lastProgress_ + seconds(owner_.options_.giveUpAfterSeconds);
                        if (now >= giveUp)
                        {
                            std::ostringstream message;
                            message << "no gitstar-server completed an evaluation job for "
                                    << owner_.options_.giveUpAfterSeconds << " s (" << pending_.size()
                                    << " jobs waiting";
                            if (!lastError_.empty())
                            {
                                message << "; last error from " << lastError_;
                            }
                            message << "); the servers are down, refusing or too slow";
                            fatal_ = message.str();
                            continue;
                        }
                        wake_.wait_until(lock, std::min(giveUp, nextServerTime(now)));
                        continue;
                    }
                    Server &server = *owner_.servers_[choice.server];
                    ++server.inFlight;
                    ++inFlight_;
                    const std::size_t attempt = ++attempts_[choice.job];
                    lock.unlock();
                    CallResult result = call(server, choice.job, attempt);
                    lock.lock();
                    --server.inFlight;
                    --inFlight_;
                    handle(server, choice.server, choice.job, std::move(result));
                    wake_.notify_all();
                }
            }

            RemoteEvaluator &owner_;
            const std::vector<EvaluationJob> &jobs_;
            std::vector<EvaluationOutcome> outcomes_;
            std::vector<std::size_t> attempts_;
            std::vector<std::size_t> lastServer_;
            /** Per job and server: why that server refused the job (empty: it did not). */
            std::vector<std::vector<std::string>> refusals_;
            std::deque<std::size_t> pending_;
            std::size_t inFlight_{0u};
            std::size_t rotation_{0u};
            Clock::time_point lastProgress_;
            std::string lastError_;
            std::string fatal_;
            std::condition_variable wake_;
        };

        std::vector<std::string> RemoteEvaluator::parseServers(const std::string &text)
        {
            std::vector<std::string> servers;
            std::stringstream stream(text);
            std::string item;
            while (std::getline(stream, item, ','))
            {
                const auto first = item.find_first_not_of(" \t");
                const auto last = item.find_last_not_of(" \t");
                if (first == std::string::npos)
                {
                    throw std::invalid_argument("--servers: empty address in '" + text + "'");
                }
                servers.push_back(item.substr(first, last - first + 1u));
            }
            if (servers.empty())
            {
                throw std::invalid_argument("--servers: no address given");
            }
            return servers;
        }

        RemoteEvaluator::RemoteEvaluator(Options options) : options_(std::move(options))
        {
            if (options_.servers.empty())
            {
                throw std::invalid_argument("RemoteEvaluator needs at least one server");
            }
            for (const std::string &address : options_.servers)
            {
                auto server = std::make_unique<Server>();
                server->address = address;
                ConnectionOptions connection = options_.connection;
                // A DNS name of a headless Service resolves to every pod; spread the calls over all of them.
                connection.loadBalancingPolicy = "round_robin";
                server->client = std::make_unique<Client>(address, connection);
                server->retryDelay = options_.retryDelaySeconds;
                server->slots = options_.slots;
                if (server->slots == 0u)
                {
                    v1::ServerInfo info;
                    const grpc::Status status = server->client->serverInfo(info, 5.0);
                    server->slots = status.ok() ? std::max<std::size_t>(1u, info.workers()) : 1u;
                    if (!status.ok() && options_.log)
                    {
                        options_.log("server " + address + " did not answer GetServerInfo (" +
                                     statusCodeName(status.error_code()) + "); assuming 1 slot");
                    }
                }
                server->statistics.address = address;
                server->statistics.slots = server->slots;
                servers_.push_back(std::move(server));
            }
        }

        RemoteEvaluator::~RemoteEvaluator() = default;

        std::vector<EvaluationOutcome> RemoteEvaluator::evaluate(const std::vector<EvaluationJob> &jobs)
        {
            if (jobs.empty())
            {
                return {};
            }
            Batch batch(*this, jobs);
            return batch.run();
        }

        std::string RemoteEvaluator::describe() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            std::size_t slots = 0u;
            std::string addresses;
            for (const auto &server : servers_)
            {
                slots += server->slots;
                addresses += (addresses.empty() ? "" : ", ") + server->address;
            }
            return "remote, " + std::to_string(servers_.size()) + " server" + (servers_.size() == 1u ? "" : "s") +
                   " (" + addresses + "), " + std::to_string(slots) + " call" + (slots == 1u ? "" : "s") + " in flight";
        }

        std::vector<RemoteEvaluator::ServerStatistics> RemoteEvaluator::statistics() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            std::vector<ServerStatistics> result;
            for (const auto &server : servers_)
            {
                result.push_back(server->statistics);
            }
            return result;
        }
    }  // namespace rgp
}  // namespace gitstar
