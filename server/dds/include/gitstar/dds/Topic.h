#pragma once

#include <string>

#include "gitstar/dds/Entity.h"
#include "gitstar/dds/Participant.h"

namespace gitstar
{
    namespace dds
    {
        /** A named topic of one IDL type (an idlc-generated descriptor). The type name on the wire is the
            descriptor's, e.g. "trajectory_msgs::msg::dds_::JointTrajectory_". */
        class Topic : public Entity
        {
        public:
            /** Throws DdsError. */
            Topic(const Participant &participant, const dds_topic_descriptor_t &descriptor, const std::string &name);

            const std::string &name() const noexcept { return name_; }

        private:
            std::string name_;
        };
    }  // namespace dds
}  // namespace gitstar
