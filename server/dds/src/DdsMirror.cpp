#include "gitstar/dds/DdsMirror.h"

#include <atomic>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <utility>

#include "RetainedPlans.h"
#include "SampleViews.h"
#include "gitstar/dds/DdsError.h"
#include "gitstar/dds/Participant.h"
#include "gitstar/dds/QosProfiles.h"
#include "gitstar/dds/Topic.h"
#include "gitstar/dds/Writer.h"

namespace gitstar
{
    namespace dds
    {
        namespace
        {
            MirrorOptions validated(MirrorOptions options)
            {
                if (options.planUpdatesTopic.empty() || options.planStatusTopic.empty() ||
                    (options.publishTrajectories && options.trajectoryTopic.empty()))
                {
                    throw std::invalid_argument("DDS topic names must not be empty");
                }
                if (options.updateHistoryDepth < 1)
                {
                    throw std::invalid_argument("DDS update history depth must be at least 1");
                }
                if (options.retainedPlans < 1)
                {
                    throw std::invalid_argument("DDS retained plans must be at least 1");
                }
                return options;
            }

            bool isSuccess(const UpdateRecord &update)
            {
                return update.resultCode.empty() || update.resultCode == "SUCCESS";
            }
        }  // namespace

        /** Everything DDS, kept out of the public header. Members are declared in creation order; the
            participant goes last on destruction and takes any remaining children with it. */
        struct DdsMirror::Impl
        {
            explicit Impl(MirrorOptions opts)
                : options(validated(std::move(opts))),
                  timing(options.sampling),
                  participant(options.domainId),
                  updatesTopic(participant, gitstar_dds_PlanUpdate_desc, options.planUpdatesTopic),
                  statusTopic(participant, gitstar_dds_PlanStatus_desc, options.planStatusTopic),
                  updatesWriter(participant, updatesTopic,
                                qos::planUpdatesWriter(options.updateHistoryDepth, options.maxBlocking)),
                  statusWriter(participant, statusTopic, qos::planStatusWriter(options.maxBlocking)),
                  updatePlans(options.retainedPlans),
                  statusPlans(options.retainedPlans)
            {
                if (options.publishTrajectories)
                {
                    trajectoryTopic.emplace(participant, trajectory_msgs_msg_dds__JointTrajectory__desc,
                                            options.trajectoryTopic);
                    trajectoryWriter.emplace(participant, *trajectoryTopic,
                                             qos::rosTrajectoryWriter(options.maxBlocking));
                }
            }

            void fail(const std::string &message) noexcept
            {
                errors.fetch_add(1, std::memory_order_relaxed);
                try
                {
                    std::lock_guard<std::mutex> lock(errorMutex);
                    lastError = message;
                }
                catch (...)
                {
                    // Keeping the message is best effort; the counter already tells the story.
                }
            }

            /** Returns 1 if the write failed, 0 if it went out, so that callers can sum their failures. */
            std::uint32_t account(dds_return_t rc, const char *what)
            {
                if (rc < 0)
                {
                    fail(std::string(what) + ": " + describeReturnCode(rc));
                    return 1;
                }
                published.fetch_add(1, std::memory_order_relaxed);
                return 0;
            }

            bool wantsTrajectory(const UpdateRecord &update) const
            {
                if (!trajectoryWriter || !update.timing || update.waypoints.empty() || !isSuccess(update))
                {
                    return false;
                }
                return update.kind == UpdateKind::Final || update.publishTrajectoryForImprovements;
            }

            std::uint32_t publishUpdate(const UpdateRecord &update)
            {
                const PlanUpdateView view(update, wallClockNanoseconds());
                std::lock_guard<std::mutex> lock(updatesMutex);
                std::uint32_t failures = account(updatesWriter.write(view.sample()), "publish plan update");
                if (const std::optional<std::string> old = updatePlans.touch(update.requestId))
                {
                    UpdateRecord key;
                    key.requestId = *old;
                    const PlanUpdateView keyView(key, 0);
                    const dds_return_t rc = updatesWriter.unregisterInstance(keyView.sample());
                    if (rc < 0)
                    {
                        fail("unregister plan update instance: " + describeReturnCode(rc));
                        ++failures;
                    }
                }
                return failures;
            }

            std::uint32_t publishTrajectory(const UpdateRecord &update)
            {
                const TrajectoryTiming &limits = *update.timing;
                if (update.jointNames.size() != limits.limits.maxVelocity.size())
                {
                    throw std::invalid_argument("trajectory: " + std::to_string(update.jointNames.size()) +
                                                " joint names but limits for " +
                                                std::to_string(limits.limits.maxVelocity.size()) + " joints");
                }
                const timing::TimedTrajectory trajectory =
                    timing.compute(update.waypoints, limits.limits, limits.scaling);
                const JointTrajectoryView view(trajectory, update.jointNames, options.frameId);
                std::lock_guard<std::mutex> lock(trajectoryMutex);
                const dds_return_t rc = trajectoryWriter->write(view.sample());
                if (account(rc, "publish joint trajectory") != 0)
                {
                    return 1;
                }
                trajectories.fetch_add(1, std::memory_order_relaxed);
                return 0;
            }

            std::uint32_t publishStatus(const StatusRecord &status)
            {
                const PlanStatusView view(status, wallClockNanoseconds());
                std::lock_guard<std::mutex> lock(statusMutex);
                std::uint32_t failures = account(statusWriter.write(view.sample()), "publish plan status");
                if (const std::optional<std::string> old = statusPlans.touch(status.requestId))
                {
                    StatusRecord key;
                    key.requestId = *old;
                    const PlanStatusView keyView(key, 0);
                    const dds_return_t rc = statusWriter.unregisterInstance(keyView.sample());
                    if (rc < 0)
                    {
                        fail("unregister plan status instance: " + describeReturnCode(rc));
                        ++failures;
                    }
                }
                return failures;
            }

            const Writer *writerFor(MirrorTopic topic) const
            {
                switch (topic)
                {
                    case MirrorTopic::PlanUpdates:
                        return &updatesWriter;
                    case MirrorTopic::PlanStatus:
                        return &statusWriter;
                    case MirrorTopic::JointTrajectory:
                        return trajectoryWriter ? &*trajectoryWriter : nullptr;
                }
                return nullptr;
            }

            const MirrorOptions options;
            const timing::StopAtWaypointsParameterization timing;
            Participant participant;
            Topic updatesTopic;
            Topic statusTopic;
            std::optional<Topic> trajectoryTopic;
            Writer updatesWriter;
            Writer statusWriter;
            std::optional<Writer> trajectoryWriter;

            std::mutex updatesMutex;
            std::mutex statusMutex;
            std::mutex trajectoryMutex;
            RetainedPlans updatePlans;
            RetainedPlans statusPlans;

            std::atomic<std::uint64_t> published{0};
            std::atomic<std::uint64_t> errors{0};
            std::atomic<std::uint64_t> trajectories{0};
            mutable std::mutex errorMutex;
            std::string lastError;
        };

        DdsMirror::DdsMirror(MirrorOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}

        DdsMirror::~DdsMirror() = default;

        std::uint32_t DdsMirror::publish(const UpdateRecord &update) noexcept
        {
            std::uint32_t failures = 0;
            try
            {
                failures += impl_->publishUpdate(update);
            }
            catch (const std::exception &e)
            {
                impl_->fail(std::string("publish plan update: ") + e.what());
                ++failures;
            }
            catch (...)
            {
                impl_->fail("publish plan update: unknown error");
                ++failures;
            }
            try
            {
                if (impl_->wantsTrajectory(update))
                {
                    failures += impl_->publishTrajectory(update);
                }
            }
            catch (const std::exception &e)
            {
                impl_->fail(std::string("publish joint trajectory: ") + e.what());
                ++failures;
            }
            catch (...)
            {
                impl_->fail("publish joint trajectory: unknown error");
                ++failures;
            }
            return failures;
        }

        std::uint32_t DdsMirror::publishStatus(const StatusRecord &status) noexcept
        {
            try
            {
                return impl_->publishStatus(status);
            }
            catch (const std::exception &e)
            {
                impl_->fail(std::string("publish plan status: ") + e.what());
            }
            catch (...)
            {
                impl_->fail("publish plan status: unknown error");
            }
            return 1;
        }

        std::uint64_t DdsMirror::samplesPublished() const noexcept
        {
            return impl_->published.load(std::memory_order_relaxed);
        }

        std::uint64_t DdsMirror::publishErrors() const noexcept
        {
            return impl_->errors.load(std::memory_order_relaxed);
        }

        std::uint64_t DdsMirror::trajectoriesPublished() const noexcept
        {
            return impl_->trajectories.load(std::memory_order_relaxed);
        }

        std::string DdsMirror::lastError() const
        {
            std::lock_guard<std::mutex> lock(impl_->errorMutex);
            return impl_->lastError;
        }

        bool DdsMirror::waitForSubscribers(MirrorTopic topic, std::uint32_t count,
                                           std::chrono::milliseconds timeout) const
        {
            const Writer *writer = impl_->writerFor(topic);
            return writer != nullptr && writer->waitForReaders(count, timeout);
        }

        const MirrorOptions &DdsMirror::options() const noexcept
        {
            return impl_->options;
        }
    }  // namespace dds
}  // namespace gitstar
