#include "gitstar/server/PlanMirrorBridge.h"

#ifdef GITSTAR_HAVE_DDS

#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "gitstar/planner/robot/BuiltinArm.h"

namespace gitstar
{
    namespace server
    {
        namespace
        {
            double scalingOrDefault(double factor)
            {
                return factor == 0.0 ? 1.0 : factor;
            }

            bool usable(const timing::NamedJointLimit &limit)
            {
                return std::isfinite(limit.maxVelocity) && limit.maxVelocity > 0.0 &&
                       std::isfinite(limit.maxAcceleration) && limit.maxAcceleration > 0.0;
            }

            dds::PlanState stateOf(const v1::PlanUpdate &update)
            {
                if (update.kind() != v1::FINAL)
                {
                    return dds::PlanState::Running;
                }
                switch (update.code())
                {
                    case v1::SUCCESS:
                        return dds::PlanState::Succeeded;
                    case v1::CANCELLED:
                        return dds::PlanState::Cancelled;
                    default:
                        return dds::PlanState::Failed;
                }
            }
        }  // namespace

        PlanMirrorBridge::PlanMirrorBridge(dds::PlanMirror &mirror, Metrics &metrics,
                                           timing::JointLimitTable robotLimits, timing::JointLimitTable urdfOverrides)
            : mirror_(mirror),
              metrics_(metrics),
              robotLimits_(std::move(robotLimits)),
              urdfOverrides_(std::move(urdfOverrides))
        {
        }

        std::optional<dds::TrajectoryTiming> PlanMirrorBridge::timingFor(const std::vector<std::string> &jointNames,
                                                                         const v1::PlanRequest &request) const
        {
            if (jointNames.empty())
            {
                return std::nullopt;
            }
            timing::JointLimitTable requestLimits;
            if (request.robot().kind_case() == v1::RobotSpec::kUrdf)
            {
                try
                {
                    requestLimits = withOverrides(timing::readUrdfJointLimits(request.robot().urdf()), urdfOverrides_);
                }
                catch (const std::invalid_argument &)
                {
                    // The service has already accepted this URDF; a robot we cannot read limits from gets no
                    // trajectory, as one without limits does.
                    return std::nullopt;
                }
            }
            const timing::JointLimitTable &table =
                request.robot().kind_case() == v1::RobotSpec::kUrdf ? requestLimits : robotLimits_;
            dds::TrajectoryTiming timing;
            for (const std::string &name : jointNames)
            {
                const auto it = table.find(name);
                // Point robots and benchmark problems have no physical limits: no trajectory, and no error.
                if (it == table.end() || !usable(it->second))
                {
                    return std::nullopt;
                }
                timing.limits.maxVelocity.push_back(it->second.maxVelocity);
                timing.limits.maxAcceleration.push_back(it->second.maxAcceleration);
            }
            timing.scaling.velocity = scalingOrDefault(request.trajectory().velocity_scaling());
            timing.scaling.acceleration = scalingOrDefault(request.trajectory().acceleration_scaling());
            return timing;
        }

        void PlanMirrorBridge::onUpdate(const PlanJob &job, const v1::PlanUpdate &update) noexcept
        {
            try
            {
                dds::UpdateRecord record;
                record.requestId = job.request.request_id();
                record.sequence = static_cast<std::uint32_t>(update.sequence());
                const bool isFinal = update.kind() == v1::FINAL;
                record.kind = isFinal ? dds::UpdateKind::Final : dds::UpdateKind::Improved;
                record.resultCode = isFinal ? v1::ResultCode_Name(update.code()) : "";
                record.cost = update.cost();
                record.elapsedSeconds = update.elapsed();
                record.jointNames.assign(update.path().joint_names().begin(), update.path().joint_names().end());
                record.waypoints.reserve(static_cast<std::size_t>(update.path().waypoints_size()));
                for (const auto &waypoint : update.path().waypoints())
                {
                    record.waypoints.emplace_back(waypoint.positions().begin(), waypoint.positions().end());
                }
                record.publishTrajectoryForImprovements = job.request.trajectory().publish_improvements();
                // Limits are only looked up (for a URDF robot: parsed) when a trajectory can follow.
                if ((isFinal && update.code() == v1::SUCCESS) || record.publishTrajectoryForImprovements)
                {
                    record.timing = timingFor(record.jointNames, job.request);
                }
                countFailures(mirror_.publish(record));

                dds::StatusRecord status;
                status.requestId = record.requestId;
                status.state = stateOf(update);
                status.resultCode = record.resultCode;
                status.planner = update.planner_id();
                status.updates = record.sequence;
                status.bestCost = update.cost();
                status.elapsedSeconds = update.elapsed();
                countFailures(mirror_.publishStatus(status));
            }
            catch (const std::exception &error)
            {
                // Only allocation can fail here; the plan must not notice.
                spdlog::warn("dds mirror request_id={} skipped an update: {}", job.request.request_id(), error.what());
                countFailures(1);
            }
        }

        void PlanMirrorBridge::onStart(const PlanJob &job) noexcept
        {
            publishStateWithoutUpdates(job, dds::PlanState::Running, "", "start");
        }

        void PlanMirrorBridge::onQueued(const PlanJob &job) noexcept
        {
            publishStateWithoutUpdates(job, dds::PlanState::Queued, "", "queued");
        }

        void PlanMirrorBridge::onWithdrawn(const PlanJob &job) noexcept
        {
            publishStateWithoutUpdates(job, dds::PlanState::Cancelled, v1::ResultCode_Name(v1::CANCELLED), "withdrawn");
        }

        void PlanMirrorBridge::publishStateWithoutUpdates(const PlanJob &job, dds::PlanState state,
                                                          const std::string &resultCode, const char *event) noexcept
        {
            try
            {
                dds::StatusRecord status;
                status.requestId = job.request.request_id();
                status.state = state;
                status.resultCode = resultCode;
                status.planner = job.plannerId;
                status.elapsedSeconds = std::chrono::duration<double>(SteadyClock::now() - job.received).count();
                countFailures(mirror_.publishStatus(status));
            }
            catch (const std::exception &error)
            {
                spdlog::warn("dds mirror request_id={} skipped the {} status: {}", job.request.request_id(), event,
                             error.what());
                countFailures(1);
            }
        }

        void PlanMirrorBridge::countFailures(std::uint32_t failures) noexcept
        {
            if (failures == 0)
            {
                return;
            }
            metrics_.countDdsPublishErrors(failures);
            const std::uint64_t before = failures_.fetch_add(failures);
            // A controller that stops acknowledging makes every write fail; log the first and then every 100th.
            if (before == 0 || before / 100 != (before + failures) / 100)
            {
                try
                {
                    spdlog::warn("dds publish failed ({} so far, the plans carry on): {}", before + failures,
                                 mirror_.lastError());
                }
                catch (...)
                {
                    // Logging is best effort; the counter is the record.
                }
            }
        }

        timing::JointLimitTable withOverrides(timing::JointLimitTable base, const timing::JointLimitTable &overrides)
        {
            for (const auto &[name, extra] : overrides)
            {
                timing::NamedJointLimit &limit = base[name];
                if (extra.maxVelocity > 0.0)
                {
                    limit.maxVelocity = extra.maxVelocity;
                }
                if (extra.maxAcceleration > 0.0)
                {
                    limit.maxAcceleration = extra.maxAcceleration;
                }
            }
            return base;
        }

        timing::JointLimitTable builtinRobotLimits()
        {
            return withOverrides(timing::readUrdfJointLimits(robot::builtinArmUrdf()),
                                 timing::builtinArmAccelerationLimits());
        }

        timing::JointLimitTable readJointLimitOverrides(const std::string &path)
        {
            std::ifstream in(path);
            if (!in)
            {
                throw std::invalid_argument("--dds-joint-limits: cannot read " + path);
            }
            const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            try
            {
                return timing::parseJointLimitsYaml(text);
            }
            catch (const std::invalid_argument &error)
            {
                throw std::invalid_argument("--dds-joint-limits " + path + ": " + error.what());
            }
        }
    }  // namespace server
}  // namespace gitstar

#endif  // GITSTAR_HAVE_DDS
