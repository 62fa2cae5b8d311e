#include "gitstar/dds/DdsEcho.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <iostream>
#include <mutex>
#include <stdexcept>
#include <string>

#include "SampleFormat.h"
#include "SampleViews.h"
#include "gitstar/dds/DataAvailableListener.h"
#include "gitstar/dds/Participant.h"
#include "gitstar/dds/QosProfiles.h"
#include "gitstar/dds/Reader.h"
#include "gitstar/dds/Topic.h"
#include "gitstar/dds/WaitSet.h"

namespace gitstar
{
    namespace dds
    {
        namespace
        {
            enum class EchoType
            {
                Update,
                Status,
                Trajectory
            };

            bool endsWith(const std::string &text, const std::string &suffix)
            {
                return text.size() >= suffix.size() &&
                       text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
            }

            EchoType resolveType(const EchoOptions &options)
            {
                if (options.type == "update")
                {
                    return EchoType::Update;
                }
                if (options.type == "status")
                {
                    return EchoType::Status;
                }
                if (options.type == "trajectory")
                {
                    return EchoType::Trajectory;
                }
                if (!options.type.empty())
                {
                    throw std::invalid_argument("unknown --type '" + options.type +
                                                "' (expected update, status or trajectory)");
                }
                if (options.topic.rfind("rt/", 0) == 0)
                {
                    return EchoType::Trajectory;
                }
                return endsWith(options.topic, "status") ? EchoType::Status : EchoType::Update;
            }

            /** Prints one valid sample; the JSON form adds the receive time so that latency can be measured on
                one host. */
            void print(EchoType type, const LoanedSamples &samples, std::size_t i, const EchoOptions &options,
                       std::ostream &out)
            {
                if (options.json)
                {
                    // Stamped before formatting, so that the latency it shows is DDS's, not ours.
                    const std::int64_t receivedNs = wallClockNanoseconds();
                    nlohmann::json object;
                    switch (type)
                    {
                        case EchoType::Update:
                            object = toJson(samples.sample<gitstar_dds_PlanUpdate>(i));
                            break;
                        case EchoType::Status:
                            object = toJson(samples.sample<gitstar_dds_PlanStatus>(i));
                            break;
                        case EchoType::Trajectory:
                            object = toJson(samples.sample<trajectory_msgs_msg_dds__JointTrajectory_>(i));
                            break;
                    }
                    object["topic"] = options.topic;
                    object["received_ns"] = receivedNs;
                    out << object.dump() << std::endl;
                    return;
                }
                switch (type)
                {
                    case EchoType::Update:
                        out << toText(samples.sample<gitstar_dds_PlanUpdate>(i), options.brief) << std::endl;
                        break;
                    case EchoType::Status:
                        out << toText(samples.sample<gitstar_dds_PlanStatus>(i)) << std::endl;
                        break;
                    case EchoType::Trajectory:
                        out << toText(samples.sample<trajectory_msgs_msg_dds__JointTrajectory_>(i), options.brief)
                            << std::endl;
                        break;
                }
            }

            const dds_topic_descriptor_t &descriptorFor(EchoType type)
            {
                switch (type)
                {
                    case EchoType::Update:
                        return gitstar_dds_PlanUpdate_desc;
                    case EchoType::Status:
                        return gitstar_dds_PlanStatus_desc;
                    case EchoType::Trajectory:
                        break;
                }
                return trajectory_msgs_msg_dds__JointTrajectory__desc;
            }

            Qos readerQosFor(EchoType type)
            {
                switch (type)
                {
                    case EchoType::Update:
                        // Deep enough that a burst of improvements of one plan is not thinned out.
                        return qos::planUpdatesReader(1000);
                    case EchoType::Status:
                        return qos::planStatusReader();
                    case EchoType::Trajectory:
                        break;
                }
                return qos::rosTrajectoryReader();
            }

            using Clock = std::chrono::steady_clock;

            /** What both ways of waking share: the match announcement, the stop flag and the timeout. */
            class EchoClock
            {
            public:
                explicit EchoClock(const EchoOptions &options)
                    : options_(options),
                      bounded_(options.timeoutSeconds > 0.0),
                      deadline_(Clock::now() +
                                std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(bounded_ ? options.timeoutSeconds : 0.0)))
                {
                }

                /** Announces the match once; returns the exit code when the echo must end now (stopped: 0,
                    timed out: 2), otherwise -1 and in slice how long to wait before asking again. */
                int poll(const Reader &reader, std::uint64_t received, std::chrono::nanoseconds &slice)
                {
                    // A VOLATILE reader only gets what is written after it has matched the writer, so publishers
                    // (tests, scripts) wait for this line before writing.
                    if (!matchAnnounced_ && reader.matchedWriters() > 0)
                    {
                        std::cerr << "dds-echo: matched " << reader.matchedWriters() << " writer(s) on "
                                  << options_.topic << std::endl;
                        matchAnnounced_ = true;
                    }
                    if (options_.stop != nullptr && options_.stop->load())
                    {
                        return 0;
                    }
                    slice = std::chrono::milliseconds(100);
                    if (bounded_)
                    {
                        const auto left = deadline_ - Clock::now();
                        if (left <= Clock::duration::zero())
                        {
                            std::cerr << "dds-echo: timed out after " << options_.timeoutSeconds << " s with "
                                      << received << " sample(s)" << std::endl;
                            return 2;
                        }
                        slice = std::min(slice, std::chrono::duration_cast<std::chrono::nanoseconds>(left));
                    }
                    return -1;
                }

            private:
                const EchoOptions &options_;
                bool bounded_;
                Clock::time_point deadline_;
                bool matchAnnounced_{false};
            };

            /** Prints every valid sample taken from reader; returns true once count samples have been printed. */
            bool printAll(dds_entity_t reader, EchoType type, const EchoOptions &options, std::ostream &out,
                          std::uint64_t &received)
            {
                while (true)
                {
                    const LoanedSamples samples = LoanedSamples::take(reader, 64);
                    if (samples.size() == 0)
                    {
                        return false;
                    }
                    for (std::size_t i = 0; i < samples.size(); ++i)
                    {
                        if (!samples.info(i).valid_data)
                        {
                            continue;
                        }
                        print(type, samples, i, options, out);
                        ++received;
                        if (options.count > 0 && received >= options.count)
                        {
                            return true;
                        }
                    }
                }
            }

            /** Wakes a thread of ours through a wait set for each batch of samples. */
            int echoThroughWaitSet(const Participant &participant, const Topic &topic, EchoType type,
                                   const EchoOptions &options, std::ostream &out)
            {
                const Reader reader(participant, topic, readerQosFor(type));
                WaitSet waitSet(participant);
                waitSet.attachDataAvailable(reader);
                EchoClock clock(options);
                std::uint64_t received = 0;
                while (true)
                {
                    std::chrono::nanoseconds slice{};
                    if (const int code = clock.poll(reader, received, slice); code >= 0)
                    {
                        return code;
                    }
                    waitSet.wait(slice);
                    if (printAll(reader.handle(), type, options, out, received))
                    {
                        return 0;
                    }
                }
            }

            /** Takes and prints on Cyclone's receive thread, from a listener; this thread only watches the clock. */
            int echoThroughListener(const Participant &participant, const Topic &topic, EchoType type,
                                    const EchoOptions &options, std::ostream &out)
            {
                std::mutex mutex;
                std::condition_variable changed;
                std::uint64_t received = 0;
                bool done = false;
                std::string error;
                const DataAvailableListener listener(
                    [&](dds_entity_t handle)
                    {
                        std::lock_guard<std::mutex> lock(mutex);
                        if (done)
                        {
                            return;
                        }
                        try
                        {
                            done = printAll(handle, type, options, out, received);
                        }
                        catch (const std::exception &e)
                        {
                            // Cyclone's thread must not see an exception; the echo's own thread reports it.
                            error = e.what();
                            done = true;
                        }
                        if (done)
                        {
                            changed.notify_all();
                        }
                    });
                const Reader reader(participant, topic, readerQosFor(type), listener);
                EchoClock clock(options);
                std::unique_lock<std::mutex> lock(mutex);
                while (!done)
                {
                    std::chrono::nanoseconds slice{};
                    const std::uint64_t soFar = received;
                    lock.unlock();
                    const int code = clock.poll(reader, soFar, slice);
                    lock.lock();
                    if (code >= 0)
                    {
                        // The listener prints nothing more once done is set; the reader goes before it.
                        done = true;
                        return code;
                    }
                    changed.wait_for(lock, slice, [&] { return done; });
                }
                if (!error.empty())
                {
                    throw std::runtime_error(error);
                }
                return 0;
            }
        }  // namespace

        int runDdsEcho(const EchoOptions &options, std::ostream &out)
        {
            try
            {
                const EchoType type = resolveType(options);
                const Participant participant(options.domainId);
                const Topic topic(participant, descriptorFor(type), options.topic);
                return options.listener ? echoThroughListener(participant, topic, type, options, out)
                                        : echoThroughWaitSet(participant, topic, type, options, out);
            }
            catch (const std::exception &e)
            {
                std::cerr << "dds-echo: " << e.what() << std::endl;
                return 1;
            }
        }
    }  // namespace dds
}  // namespace gitstar
