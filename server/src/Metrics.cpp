#include "gitstar/server/Metrics.h"

#include <fstream>

#include <prometheus/metric_family.h>
#include <unistd.h>

namespace gitstar
{
    namespace server
    {
        namespace
        {
            /** Buckets from 1 ms to 30 s, roughly 1-2.5-5 per decade. */
            prometheus::Histogram::BucketBoundaries latencyBuckets()
            {
                return {0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0, 30.0};
            }

            prometheus::MetricFamily single(const std::string &name, const std::string &help,
                                            prometheus::MetricType type, double value)
            {
                prometheus::MetricFamily family;
                family.name = name;
                family.help = help;
                family.type = type;
                prometheus::ClientMetric metric;
                if (type == prometheus::MetricType::Counter)
                {
                    metric.counter.value = value;
                }
                else
                {
                    metric.gauge.value = value;
                }
                family.metric.push_back(metric);
                return family;
            }

            /** Figures that are cheaper to read at scrape time than to keep up to date. */
            class ScrapeTimeCollector : public prometheus::Collectable
            {
            public:
                explicit ScrapeTimeCollector(std::function<CacheStatistics()> cache) : cache_(std::move(cache)) {}

                std::vector<prometheus::MetricFamily> Collect() const override
                {
                    using prometheus::MetricType;
                    const CacheStatistics stats = cache_();
                    return {
                        single("gitstar_scene_cache_entries", "Scenes held in the cache", MetricType::Gauge,
                               static_cast<double>(stats.entries)),
                        single("gitstar_scene_cache_bytes", "Bytes the cached scenes account for", MetricType::Gauge,
                               static_cast<double>(stats.bytes)),
                        single("gitstar_scene_cache_hits_total", "Scene lookups that found the scene",
                               MetricType::Counter, static_cast<double>(stats.hits)),
                        single("gitstar_scene_cache_misses_total", "Scene lookups that did not find the scene",
                               MetricType::Counter, static_cast<double>(stats.misses)),
                        single("gitstar_scene_cache_evictions_total", "Scenes evicted to respect the byte budget",
                               MetricType::Counter, static_cast<double>(stats.evictions)),
                        single("process_resident_memory_bytes", "Resident memory size in bytes", MetricType::Gauge,
                               Metrics::residentMemoryBytes()),
                    };
                }

            private:
                std::function<CacheStatistics()> cache_;
            };
        }  // namespace

        Metrics::Metrics(std::function<CacheStatistics()> cacheStatistics)
            : registry_(std::make_shared<prometheus::Registry>()),
              scrapeTime_(std::make_shared<ScrapeTimeCollector>(std::move(cacheStatistics))),
              requests_(prometheus::BuildCounter()
                            .Name("gitstar_plan_requests_total")
                            .Help("Plan requests by planner and outcome (domain result code or gRPC status)")
                            .Register(*registry_)),
              planDuration_(prometheus::BuildHistogram()
                                .Name("gitstar_plan_duration_seconds")
                                .Help("Wall time of a plan request from arrival to its FINAL update")
                                .Register(*registry_)
                                .Add({}, latencyBuckets())),
              timeToFirst_(prometheus::BuildHistogram()
                               .Name("gitstar_time_to_first_solution_seconds")
                               .Help("Time from a plan request's arrival to its first solution")
                               .Register(*registry_)
                               .Add({}, latencyBuckets())),
              updatesStreamed_(prometheus::BuildCounter()
                                   .Name("gitstar_solution_updates_streamed_total")
                                   .Help("Plan updates (IMPROVED and FINAL) handed to gRPC")
                                   .Register(*registry_)
                                   .Add({})),
              collisionChecks_(prometheus::BuildCounter()
                                   .Name("gitstar_collision_checks_total")
                                   .Help("State validity checks made by planners")
                                   .Register(*registry_)
                                   .Add({})),
              ddsPublishErrors_(prometheus::BuildCounter()
                                    .Name("gitstar_dds_publish_errors_total")
                                    .Help("DDS samples (updates, trajectories, status) that could not be written")
                                    .Register(*registry_)
                                    .Add({})),
              inflight_(prometheus::BuildGauge()
                            .Name("gitstar_inflight_plans")
                            .Help("Plans being planned now")
                            .Register(*registry_)
                            .Add({})),
              queueDepth_(prometheus::BuildGauge()
                              .Name("gitstar_queue_depth")
                              .Help("Plans admitted and waiting for a worker")
                              .Register(*registry_)
                              .Add({})),
              workers_(prometheus::BuildGauge()
                           .Name("gitstar_workers")
                           .Help("Planning worker threads")
                           .Register(*registry_)
                           .Add({})),
              evaluations_(prometheus::BuildCounter()
                               .Name("gitstar_evaluations_total")
                               .Help("RGP Evaluate calls by gRPC status")
                               .Register(*registry_)),
              evaluationRuns_(prometheus::BuildCounter()
                                  .Name("gitstar_evaluation_runs_total")
                                  .Help("Planner runs made for Evaluate calls")
                                  .Register(*registry_)
                                  .Add({}))
        {
        }

        std::vector<std::weak_ptr<prometheus::Collectable>> Metrics::collectables() const
        {
            return {registry_, scrapeTime_};
        }

        void Metrics::countPlanRequest(const std::string &planner, const std::string &code)
        {
            // Family::Add is thread-safe, but keep the lookup-or-create and increment together for clarity.
            std::lock_guard<std::mutex> lock(requestsMutex_);
            requests_.Add({{"planner", planner}, {"code", code}}).Increment();
        }

        void Metrics::countEvaluation(const std::string &code)
        {
            std::lock_guard<std::mutex> lock(requestsMutex_);
            evaluations_.Add({{"code", code}}).Increment();
        }

        double Metrics::residentMemoryBytes()
        {
            std::ifstream statm("/proc/self/statm");
            long pages = 0;
            long resident = 0;
            if (!(statm >> pages >> resident))
            {
                return 0.0;
            }
            return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
        }
    }  // namespace server
}  // namespace gitstar
