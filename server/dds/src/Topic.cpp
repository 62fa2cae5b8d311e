#include "gitstar/dds/Topic.h"

#include "gitstar/dds/DdsError.h"

namespace gitstar
{
    namespace dds
    {
        Topic::Topic(const Participant &participant, const dds_topic_descriptor_t &descriptor, const std::string &name)
            : Entity(throwIfError(dds_create_topic(participant.handle(), &descriptor, name.c_str(), nullptr, nullptr),
                                  "create topic '" + name + "' of type " + descriptor.m_typename)),
              name_(name)
        {
        }
    }  // namespace dds
}  // namespace gitstar
