#include "gitstar/dds/DdsError.h"

namespace gitstar
{
    namespace dds
    {
        DdsError::DdsError(const std::string &operation, dds_return_t code)
            : std::runtime_error(operation + ": " + describeReturnCode(code)), code_(code)
        {
        }

        std::string describeReturnCode(dds_return_t code)
        {
            return dds_strretcode(code);
        }

        dds_return_t throwIfError(dds_return_t result, const std::string &operation)
        {
            if (result < 0)
            {
                throw DdsError(operation, result);
            }
            return result;
        }
    }  // namespace dds
}  // namespace gitstar
