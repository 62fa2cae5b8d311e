// A real Prometheus server scrapes gitstar-server's /metrics and reads gitstar_plan_requests_total back.
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "service_test_support.h"

using namespace gitstar;
using namespace gitstar::servicetest;

TEST(ServicePrometheus, PrometheusScrapesPlanRequestCounter)
{
    if (access("/usr/bin/prometheus", X_OK) != 0)
    {
        GTEST_SKIP() << "/usr/bin/prometheus is not installed";
    }
    ServerProcess server({"--workers", "1"});
    ASSERT_TRUE(server.started());
    for (int i = 0; i < 2; ++i)
    {
        std::vector<v1::PlanUpdate> updates;
        ASSERT_TRUE(server.client().plan(problemRequest("dividing_walls", 4, 0.2, "rrtconnect"), updates).ok());
    }

    // The exposition itself, straight from the exporter.
    const std::string scrape = runCommand("curl -s --max-time 10 http://" + server.metricsAddress() + "/metrics");
    for (const char *name :
         {"gitstar_plan_requests_total", "gitstar_plan_duration_seconds_bucket",
          "gitstar_time_to_first_solution_seconds_bucket", "gitstar_solution_updates_streamed_total",
          "gitstar_inflight_plans", "gitstar_queue_depth", "gitstar_workers", "gitstar_scene_cache_entries",
          "gitstar_scene_cache_bytes", "gitstar_scene_cache_hits_total", "gitstar_scene_cache_misses_total",
          "gitstar_scene_cache_evictions_total", "gitstar_collision_checks_total", "process_resident_memory_bytes"})
    {
        EXPECT_NE(scrape.find(name), std::string::npos) << name << " missing from /metrics";
    }

    const std::string directory = "/tmp/gitstar-prometheus-" + std::to_string(getpid());
    runCommand("rm -rf " + directory + " && mkdir -p " + directory);
    {
        std::ofstream config(directory + "/prometheus.yml");
        config << "global:\n  scrape_interval: 1s\nscrape_configs:\n  - job_name: gitstar\n    static_configs:\n"
               << "      - targets: ['" << server.metricsAddress() << "']\n";
    }
    const int port = freeLoopbackPort();
    ASSERT_GT(port, 0);
    const std::string web = "127.0.0.1:" + std::to_string(port);
    ChildProcess prometheus({"/usr/bin/prometheus", "--config.file=" + directory + "/prometheus.yml",
                             "--storage.tsdb.path=" + directory + "/tsdb", "--web.listen-address=" + web},
                            directory + "/prometheus.log");
    std::string answer;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(90);
    bool found = false;
    while (!found && std::chrono::steady_clock::now() < until && prometheus.running())
    {
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
        answer = runCommand("curl -s --max-time 5 'http://" + web +
                            "/api/v1/query?query=sum(gitstar_plan_requests_total%7Bcode%3D%22SUCCESS%22%7D)'");
        found = answer.find("\"status\":\"success\"") != std::string::npos &&
                answer.find("\"value\":[") != std::string::npos;
    }
    ASSERT_TRUE(found) << "last answer: " << answer;
    // The value is the last element: [timestamp,"2"].
    const auto valueAt = answer.rfind(",\"");
    ASSERT_NE(valueAt, std::string::npos);
    EXPECT_EQ(std::stod(answer.substr(valueAt + 2)), 2.0) << answer;
    prometheus.kill(SIGTERM);
    prometheus.wait(20.0);
    runCommand("rm -rf " + directory);
}
