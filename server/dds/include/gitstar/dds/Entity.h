#pragma once

#include <dds/dds.h>

namespace gitstar
{
    namespace dds
    {
        /** Owns one Cyclone entity handle and deletes it on destruction. Move-only. Deleting a participant also
            deletes its children; deleting a child afterwards is a harmless no-op, so owners may be destroyed in
            any order. */
        class Entity
        {
        public:
            Entity() = default;
            /** Takes ownership of a valid (positive) handle. */
            explicit Entity(dds_entity_t handle) noexcept : handle_(handle) {}
            ~Entity();
            Entity(const Entity &) = delete;
            Entity &operator=(const Entity &) = delete;
            Entity(Entity &&other) noexcept;
            Entity &operator=(Entity &&other) noexcept;

            dds_entity_t handle() const noexcept { return handle_; }

            explicit operator bool() const noexcept { return handle_ > 0; }

        private:
            void reset() noexcept;

            dds_entity_t handle_{0};
        };
    }  // namespace dds
}  // namespace gitstar
