#include "gitstar/server/WorkerPool.h"

#include <algorithm>

namespace gitstar
{
    namespace server
    {
        WorkerPool::WorkerPool(unsigned int workers, std::size_t queueDepth, const RunnerFactory &factory,
                               LoadObserver observer)
            : observer_(std::move(observer)), queueDepth_(queueDepth)
        {
            const unsigned int count = std::max(1u, workers);
            threads_.reserve(count);
            for (unsigned int i = 0; i < count; ++i)
            {
                threads_.emplace_back(&WorkerPool::workerLoop, this, i, factory(i));
            }
        }

        WorkerPool::~WorkerPool()
        {
            stop();
        }

        bool WorkerPool::trySubmit(PlanSessionPtr session)
        {
            return admit({std::move(session), nullptr});
        }

        bool WorkerPool::trySubmitTask(PoolTaskPtr task)
        {
            return admit({nullptr, std::move(task)});
        }

        bool WorkerPool::withdraw(const PlanSessionPtr &session)
        {
            return remove(session.get(), nullptr);
        }

        bool WorkerPool::withdrawTask(const PoolTaskPtr &task)
        {
            return remove(nullptr, task.get());
        }

        bool WorkerPool::admit(Entry entry)
        {
            {
                std::lock_guard<std::mutex> lock(mutex_);
                // Idle workers take jobs at once, so the queue may hold one job per idle worker on top of its depth.
                const std::size_t idle = threads_.size() - std::min(threads_.size(), running_);
                if (stopping_ || queue_.size() >= queueDepth_ + idle)
                {
                    return false;
                }
                queue_.push_back(std::move(entry));
            }
            wake_.notify_one();
            notifyLoad();
            return true;
        }

        bool WorkerPool::remove(const PlanSession *session, const PoolTask *task)
        {
            {
                std::lock_guard<std::mutex> lock(mutex_);
                auto it = std::find_if(queue_.begin(), queue_.end(),
                                       [&](const Entry &entry)
                                       { return entry.session.get() == session && entry.task.get() == task; });
                if (it == queue_.end())
                {
                    return false;
                }
                queue_.erase(it);
            }
            notifyLoad();
            return true;
        }

        void WorkerPool::notifyLoad()
        {
            if (!observer_)
            {
                return;
            }
            std::size_t queued = 0;
            std::size_t running = 0;
            {
                std::lock_guard<std::mutex> lock(mutex_);
                queued = queue_.size();
                running = running_;
            }
            observer_(queued, running);
        }

        void WorkerPool::stop()
        {
            {
                std::lock_guard<std::mutex> lock(mutex_);
                stopping_ = true;
            }
            wake_.notify_all();
            for (auto &thread : threads_)
            {
                if (thread.joinable())
                {
                    thread.join();
                }
            }
        }

        std::size_t WorkerPool::queued() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            return queue_.size();
        }

        std::size_t WorkerPool::running() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            return running_;
        }

        void WorkerPool::workerLoop(unsigned int /*index*/, std::unique_ptr<JobRunner> runner)
        {
            for (;;)
            {
                Entry entry;
                {
                    std::unique_lock<std::mutex> lock(mutex_);
                    wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
                    if (queue_.empty())
                    {
                        return;
                    }
                    entry = std::move(queue_.front());
                    queue_.pop_front();
                    ++running_;
                }
                notifyLoad();
                try
                {
                    if (entry.session)
                    {
                        runner->run(entry.session);
                    }
                    else
                    {
                        entry.task->run();
                    }
                }
                catch (...)
                {
                    // A runner reports its own failures on the stream; one that escapes must not end the worker.
                }
                {
                    std::lock_guard<std::mutex> lock(mutex_);
                    --running_;
                }
                notifyLoad();
            }
        }
    }  // namespace server
}  // namespace gitstar
