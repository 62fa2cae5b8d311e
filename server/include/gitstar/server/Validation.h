#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <grpcpp/support/status.h>

#include "gitstar/v1/planning.pb.h"
#include "gitstar/v1/scene.pb.h"

namespace gitstar
{
    namespace server
    {
        /** Server-wide bounds on what a request may ask for. */
        struct RequestLimits
        {
            /** Largest allowed_planning_time, in seconds. */
            double maxBudget{60.0};
            std::size_t maxRequestIdBytes{128};
            std::size_t maxGoals{256};
            unsigned int maxDimension{64};
            std::size_t maxSceneObjects{100000};
            std::size_t maxUrdfBytes{4u << 20};
        };

        /** Checks everything about a request that does not depend on server state: finite numbers, sizes,
            ranges, required fields and dimensions that are known from the request alone (a point robot's).
            Returns OK or INVALID_ARGUMENT whose message starts with the offending field's path, e.g.
            "goals[2].joint_configuration.positions[1]: not a finite number". This is the fuzzing entry point:
            it must never crash, throw, or allocate without bound on any input. */
        grpc::Status validatePlanRequest(const v1::PlanRequest &request, const RequestLimits &limits);

        /** Checks a scene: finite poses and sizes, positive extents, well-formed meshes and octrees.
            Field paths in messages are prefixed with prefix (e.g. "scene"). */
        grpc::Status validateScene(const v1::Scene &scene, const std::string &prefix, const RequestLimits &limits);

        /** Maps a joint state onto a robot's joints. Without names, positions must be exactly one per joint, in
            order. With names, each joint must be named exactly once. On error, returns INVALID_ARGUMENT naming
            field (e.g. "start_state.names[3]: unknown joint 'elbow'"). */
        grpc::Status mapJointState(const v1::JointState &state, const std::vector<std::string> &jointNames,
                                   const std::string &field, std::vector<double> &positions);

        /** Splits a planner id "name:heuristic" into its parts; heuristic is empty without a colon. */
        void splitPlannerId(const std::string &plannerId, std::string &name, std::string &heuristic);

        /** An INVALID_ARGUMENT status whose message is "field: what". */
        grpc::Status invalidField(const std::string &field, const std::string &what);
    }  // namespace server
}  // namespace gitstar
