#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <prometheus/collectable.h>
#include <prometheus/counter.h>
#include <prometheus/family.h>
#include <prometheus/gauge.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>

#include "gitstar/server/LruByteCache.h"

namespace gitstar
{
    namespace server
    {
        /** The server's Prometheus metrics. Counters and histograms are updated by the code that sees the event;
            the scene-cache figures and resident memory are read when Prometheus scrapes. */
        class Metrics
        {
        public:
            /** cacheStatistics is called at each scrape. */
            explicit Metrics(std::function<CacheStatistics()> cacheStatistics);

            /** Everything to register with the exposer. */
            std::vector<std::weak_ptr<prometheus::Collectable>> collectables() const;

            /** One finished or refused plan request. code is a ResultCode name for served plans and a gRPC status
                name (INVALID_ARGUMENT, RESOURCE_EXHAUSTED...) for refused ones. */
            void countPlanRequest(const std::string &planner, const std::string &code);

            /** One finished or refused Evaluate call, by gRPC status name. */
            void countEvaluation(const std::string &code);
            void countEvaluationRuns(double runs) { evaluationRuns_.Increment(runs); }

            void observePlanDuration(double seconds) { planDuration_.Observe(seconds); }
            void observeTimeToFirstSolution(double seconds) { timeToFirst_.Observe(seconds); }
            void countUpdatesStreamed(double updates) { updatesStreamed_.Increment(updates); }
            void countCollisionChecks(double checks) { collisionChecks_.Increment(checks); }
            /** DDS samples the mirror could not write at run time (the plans themselves were unaffected). */
            void countDdsPublishErrors(double failures) { ddsPublishErrors_.Increment(failures); }
            double ddsPublishErrors() const { return ddsPublishErrors_.Value(); }

            void setInflight(double plans) { inflight_.Set(plans); }
            void setQueueDepth(double queued) { queueDepth_.Set(queued); }
            void setWorkers(double workers) { workers_.Set(workers); }

            /** Bytes of resident memory of this process (from /proc/self/statm). */
            static double residentMemoryBytes();

        private:
            std::shared_ptr<prometheus::Registry> registry_;
            std::shared_ptr<prometheus::Collectable> scrapeTime_;
            prometheus::Family<prometheus::Counter> &requests_;
            prometheus::Histogram &planDuration_;
            prometheus::Histogram &timeToFirst_;
            prometheus::Counter &updatesStreamed_;
            prometheus::Counter &collisionChecks_;
            prometheus::Counter &ddsPublishErrors_;
            prometheus::Gauge &inflight_;
            prometheus::Gauge &queueDepth_;
            prometheus::Gauge &workers_;
            prometheus::Family<prometheus::Counter> &evaluations_;
            prometheus::Counter &evaluationRuns_;
            std::mutex requestsMutex_;
        };
    }  // namespace server
}  // namespace gitstar
