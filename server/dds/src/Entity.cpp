#include "gitstar/dds/Entity.h"

#include <utility>

namespace gitstar
{
    namespace dds
    {
        Entity::~Entity()
        {
            reset();
        }

        Entity::Entity(Entity &&other) noexcept : handle_(std::exchange(other.handle_, 0)) {}

        Entity &Entity::operator=(Entity &&other) noexcept
        {
            if (this != &other)
            {
                reset();
                handle_ = std::exchange(other.handle_, 0);
            }
            return *this;
        }

        void Entity::reset() noexcept
        {
            if (handle_ > 0)
            {
                // Fails with "already deleted" when the participant went first; nothing to do then.
                (void)dds_delete(handle_);
                handle_ = 0;
            }
        }
    }  // namespace dds
}  // namespace gitstar
