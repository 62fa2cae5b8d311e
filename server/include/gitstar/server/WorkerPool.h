#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "gitstar/server/PlanSession.h"

namespace gitstar
{
    namespace server
    {
        /** What a worker thread owns and reuses across requests (planner, SpaceInformation, collision objects). */
        class JobRunner
        {
        public:
            virtual ~JobRunner() = default;
            /** Runs one plan to its FINAL update. Called on the worker's own thread only. */
            virtual void run(const PlanSessionPtr &session) = 0;
        };

        /** Work other than a plan, e.g. an RGP evaluation job; it runs on a worker thread and counts against the
            admission queue exactly like a plan. */
        class PoolTask
        {
        public:
            virtual ~PoolTask() = default;
            /** Called on a worker's thread; must report its own failures. */
            virtual void run() = 0;
        };

        using PoolTaskPtr = std::shared_ptr<PoolTask>;

        /** A fixed set of planning threads and a bounded admission queue. Admission never waits: a request is
            either queued or refused, so a full server answers RESOURCE_EXHAUSTED instead of piling up calls. */
        class WorkerPool
        {
        public:
            using RunnerFactory = std::function<std::unique_ptr<JobRunner>(unsigned int workerIndex)>;
            /** Told (queued, running) after every change, under no lock of the pool's; for gauges. */
            using LoadObserver = std::function<void(std::size_t queued, std::size_t running)>;

            /** Starts workers threads; at most queueDepth requests wait while every worker is busy. */
            WorkerPool(unsigned int workers, std::size_t queueDepth, const RunnerFactory &factory,
                       LoadObserver observer = {});

            /** Finishes every admitted job (cancel them first for a quick stop), then joins the threads. */
            ~WorkerPool();

            WorkerPool(const WorkerPool &) = delete;
            WorkerPool &operator=(const WorkerPool &) = delete;

            /** Queues a job, or returns false at once if the queue is full or the pool is stopping. */
            bool trySubmit(PlanSessionPtr session);

            /** Takes a job back out of the queue if no worker has started it; returns true if it was removed. */
            bool withdraw(const PlanSessionPtr &session);

            /** The same for work that is not a plan. */
            bool trySubmitTask(PoolTaskPtr task);
            bool withdrawTask(const PoolTaskPtr &task);

            /** Stops admitting, lets workers finish what was admitted, and joins them. Idempotent. */
            void stop();

            unsigned int workers() const { return static_cast<unsigned int>(threads_.size()); }
            std::size_t queueDepthLimit() const { return queueDepth_; }
            std::size_t queued() const;
            std::size_t running() const;

        private:
            /** One of session or task is set. */
            struct Entry
            {
                PlanSessionPtr session;
                PoolTaskPtr task;
            };

            bool admit(Entry entry);
            bool remove(const PlanSession *session, const PoolTask *task);
            void workerLoop(unsigned int index, std::unique_ptr<JobRunner> runner);
            void notifyLoad();

            LoadObserver observer_;
            const std::size_t queueDepth_;
            mutable std::mutex mutex_;
            std::condition_variable wake_;
            std::deque<Entry> queue_;
            std::size_t running_{0};
            bool stopping_{false};
            std::vector<std::thread> threads_;
        };
    }  // namespace server
}  // namespace gitstar
