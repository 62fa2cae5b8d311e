#pragma once

#include <optional>
#include <string>

namespace gitstar
{
    namespace server
    {
        /** CPUs granted by a cgroup v2 "cpu.max" line ("max 100000" or "150000 100000"), rounded up; nothing if
            unlimited or unreadable. */
        std::optional<unsigned int> parseCgroupV2CpuMax(const std::string &line);

        /** CPUs granted by cgroup v1 cfs_quota_us / cfs_period_us, rounded up; nothing if unlimited (-1). */
        std::optional<unsigned int> parseCgroupV1Quota(long quotaMicros, long periodMicros);

        /** How many planning workers the machine grants this process: the cgroup CPU quota (v2, then v1) if
            there is one, else the CPUs in the affinity mask, else hardware_concurrency(); at least 1. */
        unsigned int availableCpus();
    }  // namespace server
}  // namespace gitstar
