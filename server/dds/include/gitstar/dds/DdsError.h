#pragma once

#include <stdexcept>
#include <string>

#include <dds/dds.h>

namespace gitstar
{
    namespace dds
    {
        /** A failed Cyclone DDS call. The message names the operation and carries dds_strretcode's text, e.g.
            "create participant on domain 300: Bad Parameter". */
        class DdsError : public std::runtime_error
        {
        public:
            DdsError(const std::string &operation, dds_return_t code);

            /** The (negative) Cyclone return code. */
            dds_return_t code() const noexcept { return code_; }

        private:
            dds_return_t code_;
        };

        /** Cyclone's text for a return code, e.g. "Timeout". */
        std::string describeReturnCode(dds_return_t code);

        /** Returns result unchanged when it is not an error (>= 0), otherwise throws DdsError naming operation.
            Cyclone encodes both entity handles and return codes this way. */
        dds_return_t throwIfError(dds_return_t result, const std::string &operation);
    }  // namespace dds
}  // namespace gitstar
