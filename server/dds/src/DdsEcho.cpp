#include "gitstar/dds/DdsEcho.h"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <stdexcept>

#include "SampleFormat.h"
#include "SampleViews.h"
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
        }  // namespace

        int runDdsEcho(const EchoOptions &options, std::ostream &out)
        {
            try
            {
                const EchoType type = resolveType(options);
                const Participant participant(options.domainId);
                const Topic topic(participant, descriptorFor(type), options.topic);
                const Reader reader(participant, topic, readerQosFor(type));
                WaitSet waitSet(participant);
                waitSet.attachDataAvailable(reader);

                using Clock = std::chrono::steady_clock;
                const bool bounded = options.timeoutSeconds > 0.0;
                const auto deadline =
                    Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(bounded ? options.timeoutSeconds : 0.0));
                std::uint64_t received = 0;
                bool matchAnnounced = false;
                while (true)
                {
                    // A VOLATILE reader only gets what is written after it has matched the writer, so publishers
                    // (tests, scripts) wait for this line before writing.
                    if (!matchAnnounced && reader.matchedWriters() > 0)
                    {
                        std::cerr << "dds-echo: matched " << reader.matchedWriters() << " writer(s) on "
                                  << options.topic << std::endl;
                        matchAnnounced = true;
                    }
                    if (options.stop != nullptr && options.stop->load())
                    {
                        return 0;
                    }
                    auto slice = std::chrono::nanoseconds(std::chrono::milliseconds(100));
                    if (bounded)
                    {
                        const auto left = deadline - Clock::now();
                        if (left <= Clock::duration::zero())
                        {
                            std::cerr << "dds-echo: timed out after " << options.timeoutSeconds << " s with "
                                      << received << " sample(s)" << std::endl;
                            return 2;
                        }
                        slice = std::min(slice, std::chrono::duration_cast<std::chrono::nanoseconds>(left));
                    }
                    waitSet.wait(slice);
                    while (true)
                    {
                        const LoanedSamples samples = reader.take(64);
                        if (samples.size() == 0)
                        {
                            break;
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
                                return 0;
                            }
                        }
                    }
                }
            }
            catch (const std::exception &e)
            {
                std::cerr << "dds-echo: " << e.what() << std::endl;
                return 1;
            }
        }
    }  // namespace dds
}  // namespace gitstar
