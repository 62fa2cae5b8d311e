// gitstar-load-dds: DDS mirror measurements through a running gitstar-server (see docs/dds.md §Benchmarks).
//
//   gitstar-load-dds latency   gRPC update sent by the server → the same update taken from DDS in this process
//   gitstar-load-dds overhead  t_init of the same plans on a server with --dds and one without, alternating
//
// Plans are sequential (one at a time), so the figures are not muddied by this tool competing with the planner.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "LoadReport.h"
#include "gitstar/client/Client.h"
#include "gitstar/dds/DataAvailableListener.h"
#include "gitstar/dds/LoopbackConfig.h"
#include "gitstar/dds/Participant.h"
#include "gitstar/dds/PlanUpdate.h"
#include "gitstar/dds/QosProfiles.h"
#include "gitstar/dds/Reader.h"
#include "gitstar/dds/Topic.h"
#include "gitstar/dds/WaitSet.h"

namespace
{
    namespace v1 = gitstar::v1;
    using gitstar::load::percentile;
    using gitstar::load::summarise;
    using gitstar::load::unixNanos;
    namespace dds = gitstar::dds;

    /** A plan_updates subscriber: remembers when each (request id, sequence) was taken. The stamp is taken as
        soon as the samples can be taken, before any decoding of ours: by a thread of ours right after its wait
        set wakes, or (listener) on Cyclone's receive thread in on_data_available, which saves one thread
        wake-up per sample. */
    class UpdateArrivals
    {
    public:
        UpdateArrivals(std::uint32_t domain, const std::string &topic, bool listener)
            : participant_(domain),
              topic_(participant_, gitstar_dds_PlanUpdate_desc, topic),
              listener_([this](dds_entity_t reader) { record(reader); })
        {
            if (listener)
            {
                reader_.emplace(participant_, topic_, dds::qos::planUpdatesReader(1000), listener_);
                return;
            }
            reader_.emplace(participant_, topic_, dds::qos::planUpdatesReader(1000));
            waitSet_.emplace(participant_);
            waitSet_->attachDataAvailable(*reader_);
            thread_ = std::thread([this] { loop(); });
        }

        ~UpdateArrivals()
        {
            stop_ = true;
            if (thread_.joinable())
            {
                waitSet_->trigger();
                thread_.join();
            }
            // Before the listener it calls: deleting the reader waits for a callback in progress.
            reader_.reset();
        }

        /** Waits until a server's writer has matched this reader. */
        bool waitForWriter(double seconds) const
        {
            const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
            while (reader_->matchedWriters() <= 0)
            {
                if (std::chrono::steady_clock::now() >= until)
                {
                    return false;
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
            }
            return true;
        }

        /** Receive time (Unix ns) of one update, waiting up to seconds for it; 0 if it never came. */
        std::int64_t receivedAt(const std::string &requestId, std::uint64_t sequence, double seconds)
        {
            const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
            std::unique_lock<std::mutex> lock(mutex_);
            const auto key = std::make_pair(requestId, sequence);
            arrived_.wait_until(lock, until, [&] { return received_.count(key) != 0; });
            const auto it = received_.find(key);
            return it == received_.end() ? 0 : it->second;
        }

    private:
        void loop()
        {
            while (!stop_)
            {
                waitSet_->wait(std::chrono::milliseconds(200));
                record(reader_->handle());
            }
        }

        /** Takes what the reader has and stamps it; on our thread or Cyclone's. */
        void record(dds_entity_t reader) noexcept
        {
            try
            {
                const std::int64_t now = unixNanos();
                const dds::LoanedSamples samples = dds::LoanedSamples::take(reader, 256);
                if (samples.size() == 0)
                {
                    return;
                }
                std::lock_guard<std::mutex> lock(mutex_);
                for (std::size_t i = 0; i < samples.size(); ++i)
                {
                    if (samples.info(i).valid_data)
                    {
                        const auto &update = samples.sample<gitstar_dds_PlanUpdate>(i);
                        received_[{update.request_id, update.sequence_number}] = now;
                    }
                }
                arrived_.notify_all();
            }
            catch (const std::exception &error)
            {
                // A sample that cannot be taken shows up as missing in the report.
                std::cerr << "gitstar-load-dds: take failed: " << error.what() << "\n";
            }
        }

        dds::Participant participant_;
        dds::Topic topic_;
        std::mutex mutex_;
        std::condition_variable arrived_;
        std::map<std::pair<std::string, std::uint64_t>, std::int64_t> received_;
        // Declared before the reader that calls it, and after what it touches.
        dds::DataAvailableListener listener_;
        std::optional<dds::Reader> reader_;
        std::optional<dds::WaitSet> waitSet_;
        std::atomic<bool> stop_{false};
        std::thread thread_;
    };

    v1::PlanRequest makeRequest(const std::string &problem, unsigned int dimension, double budget,
                                const std::string &planner, std::uint64_t seed, const std::string &id)
    {
        v1::PlanRequest request;
        request.set_request_id(id);
        request.mutable_problem()->set_name(problem);
        request.mutable_problem()->set_dimension(dimension);
        request.set_allowed_planning_time(budget);
        request.set_planner_id(planner);
        request.set_seed(seed);
        return request;
    }

    struct Settings
    {
        std::string server{"127.0.0.1:50051"};
        std::string serverWithoutDds;
        std::uint32_t domain{0};
        std::string topic{"gitstar/plan_updates"};
        bool loopback{false};
        int requests{100};
        std::string problem{"dividing_walls"};
        unsigned int dimension{4};
        double budget{0.5};
        std::string planner{"rrtstar"};
        /** Take samples in a DDS listener on Cyclone's receive thread instead of a wait-set thread of ours. */
        bool listener{false};
    };

    int connectOrFail(gitstar::Client &client, const std::string &address)
    {
        if (!client.waitForConnected(10.0))
        {
            std::cerr << "cannot connect to " << address << "\n";
            return 1;
        }
        return 0;
    }

    int runLatency(const Settings &settings)
    {
        gitstar::Client client(settings.server);
        if (connectOrFail(client, settings.server) != 0)
        {
            return 1;
        }
        UpdateArrivals arrivals(settings.domain, settings.topic, settings.listener);
        if (!arrivals.waitForWriter(60.0))
        {
            std::cerr << "no DDS writer on domain " << settings.domain << " (is the server running with --dds?)\n";
            return 1;
        }
        std::vector<double> fromServerSend, fromClientReceive;
        std::size_t missing = 0;
        const std::string prefix = "dds-latency-" + std::to_string(unixNanos()) + "-";
        for (int i = 0; i < settings.requests; ++i)
        {
            const v1::PlanRequest request =
                makeRequest(settings.problem, settings.dimension, settings.budget, settings.planner,
                            static_cast<std::uint64_t>(i + 1), prefix + std::to_string(i));
            std::vector<std::pair<v1::PlanUpdate, std::int64_t>> streamed;
            client.plan(request,
                        [&](const v1::PlanUpdate &update)
                        {
                            streamed.emplace_back(update, unixNanos());
                            return true;
                        });
            for (const auto &[update, clientReceived] : streamed)
            {
                const std::int64_t ddsReceived = arrivals.receivedAt(request.request_id(), update.sequence(), 5.0);
                if (ddsReceived == 0)
                {
                    ++missing;
                    continue;
                }
                fromServerSend.push_back(1e-9 * static_cast<double>(ddsReceived - update.timing().sent_unix_nanos()));
                fromClientReceive.push_back(1e-9 * static_cast<double>(ddsReceived - clientReceived));
            }
        }
        std::printf(
            "%d plans of %s (dim %u), %s, %.2f s each, samples taken by a %s; %zu updates never seen on "
            "DDS\n",
            settings.requests, settings.problem.c_str(), settings.dimension, settings.planner.c_str(), settings.budget,
            settings.listener ? "listener" : "wait set", missing);
        summarise("gRPC update stamped sent -> DDS sample taken", fromServerSend);
        summarise("gRPC update received -> DDS sample taken", fromClientReceive);
        return missing == 0 ? 0 : 2;
    }

    double median(std::vector<double> values)
    {
        return percentile(std::move(values), 50);
    }

    int runOverhead(const Settings &settings)
    {
        if (settings.serverWithoutDds.empty())
        {
            std::cerr << "overhead needs --server-without-dds\n";
            return 1;
        }
        gitstar::Client withDds(settings.server);
        gitstar::Client withoutDds(settings.serverWithoutDds);
        if (connectOrFail(withDds, settings.server) != 0 || connectOrFail(withoutDds, settings.serverWithoutDds) != 0)
        {
            return 1;
        }
        // A subscriber, so that the mirror does the full work of a reliable write to a live reader.
        UpdateArrivals arrivals(settings.domain, settings.topic, settings.listener);
        if (!arrivals.waitForWriter(60.0))
        {
            std::cerr << "no DDS writer on domain " << settings.domain << "\n";
            return 1;
        }
        std::vector<double> tInit[2], finalCost[2];
        std::size_t failures[2] = {0, 0};
        std::size_t improvements[2] = {0, 0};
        const std::string prefix = "dds-overhead-" + std::to_string(unixNanos()) + "-";
        for (int i = 0; i < settings.requests; ++i)
        {
            // Alternate which server goes first, so that neither always plans right after the other.
            for (int k = 0; k < 2; ++k)
            {
                const int mode = (i + k) % 2;  // 0 off, 1 on
                gitstar::Client &client = mode == 1 ? withDds : withoutDds;
                const v1::PlanRequest request = makeRequest(settings.problem, settings.dimension, settings.budget,
                                                            settings.planner, static_cast<std::uint64_t>(i + 1),
                                                            prefix + std::to_string(i) + (mode == 1 ? "-on" : "-off"));
                std::vector<v1::PlanUpdate> updates;
                const grpc::Status status = client.plan(request, updates);
                if (!status.ok() || updates.empty() || updates.back().code() != v1::SUCCESS)
                {
                    ++failures[mode];
                    continue;
                }
                tInit[mode].push_back(updates.front().elapsed());
                finalCost[mode].push_back(updates.back().cost());
                improvements[mode] += updates.size() - 1;
            }
        }
        std::printf("%d plans per mode of %s (dim %u), %s, %.2f s each, same seeds, alternating\n", settings.requests,
                    settings.problem.c_str(), settings.dimension, settings.planner.c_str(), settings.budget);
        const char *names[2] = {"DDS off", "DDS on "};
        for (int mode = 0; mode < 2; ++mode)
        {
            std::printf(
                "%s  solved=%zu failed=%zu  median t_init=%8.3f ms  p90 t_init=%8.3f ms  median cost=%.4f  "
                "improvements/plan=%.1f\n",
                names[mode], tInit[mode].size(), failures[mode], 1e3 * median(tInit[mode]),
                1e3 * percentile(tInit[mode], 90), median(finalCost[mode]),
                tInit[mode].empty()
                    ? 0.0
                    : static_cast<double>(improvements[mode]) / static_cast<double>(tInit[mode].size()));
        }
        std::printf("median t_init ratio on/off = %.3f\n", median(tInit[1]) / median(tInit[0]));
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"gitstar-load-dds: DDS mirror latency and planning overhead through running gitstar-servers"};
    app.require_subcommand(1);
    Settings settings;
    app.add_option("--server", settings.server, "gRPC address of the server running with --dds")->capture_default_str();
    app.add_option("--domain", settings.domain, "DDS domain of that server")->capture_default_str();
    app.add_option("--topic", settings.topic, "its plan_updates topic")->capture_default_str();
    app.add_flag("--loopback", settings.loopback, "keep DDS on 127.0.0.1 (as the server's --dds-loopback)");
    app.add_flag("--listener", settings.listener,
                 "take samples in a DDS listener on Cyclone's receive thread (one wake-up less per sample) instead "
                 "of a thread woken by a wait set");
    app.add_option("--requests", settings.requests, "plans (per mode for overhead)")->capture_default_str();
    app.add_option("--problem", settings.problem, "built-in problem")->capture_default_str();
    app.add_option("--dim", settings.dimension, "its dimension")->capture_default_str();
    app.add_option("--time", settings.budget, "budget of each plan, s")->capture_default_str();
    app.add_option("--planner", settings.planner)->capture_default_str();
    auto *latency = app.add_subcommand("latency", "gRPC update sent → DDS sample taken in this process");
    auto *overhead = app.add_subcommand("overhead", "t_init with DDS on vs off, alternating plans");
    overhead->add_option("--server-without-dds", settings.serverWithoutDds, "gRPC address of a server without --dds")
        ->required();
    CLI11_PARSE(app, argc, argv);

    if (settings.loopback)
    {
        // Before the first participant: Cyclone reads the variable then.
        setenv("CYCLONEDDS_URI", dds::loopbackConfig().c_str(), 1);
    }
    try
    {
        return *latency ? runLatency(settings) : runOverhead(settings);
    }
    catch (const std::exception &error)
    {
        std::cerr << "gitstar-load-dds: " << error.what() << "\n";
        return 1;
    }
}
