#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include <ompl/base/Planner.h>
#include <ompl/geometric/SimpleSetup.h>

#include "gitstar/server/Metrics.h"
#include "gitstar/server/WorkerPool.h"

namespace gitstar
{
    namespace server
    {
        /** A worker's planning machinery. It keeps one SimpleSetup (SpaceInformation, validity checker and
            collision objects) for the world it planned in last, and one planner per planner id on it; a request
            in the same world reuses them after planner->clear(), and a request in another world rebuilds them. */
        class PlanRunner : public JobRunner
        {
        public:
            /** Sees every update a plan sends, on the planner thread, after it went to the stream; for mirrors
                such as DDS. Must not block for long. */
            using UpdateObserver = std::function<void(const PlanJob &job, const v1::PlanUpdate &update)>;
            /** Sees each plan when a worker starts it, before any update, unless it was cancelled while queued;
                for mirrors that report plan state. Called with the session's state reports locked. */
            using StartObserver = std::function<void(const PlanJob &job)>;

            PlanRunner(unsigned int workerIndex, Metrics &metrics, UpdateObserver observer = {},
                       StartObserver startObserver = {});

            void run(const PlanSessionPtr &session) override;

        private:
            struct Context
            {
                std::string worldKey;
                ompl::geometric::SimpleSetupPtr setup;
                std::shared_ptr<std::atomic<std::uint64_t>> collisionChecks;
                std::shared_ptr<std::atomic<std::uint64_t>> samples;
                std::map<std::string, ompl::base::PlannerPtr> planners;
            };

            Context &contextFor(const PlanningWorld &world);
            ompl::base::PlannerPtr plannerFor(Context &context, const std::string &plannerId);

            unsigned int workerIndex_;
            Metrics &metrics_;
            UpdateObserver observer_;
            StartObserver startObserver_;
            std::unique_ptr<Context> context_;
        };
    }  // namespace server
}  // namespace gitstar
