#include "gitstar/server/CpuQuota.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include <sched.h>

namespace gitstar
{
    namespace server
    {
        std::optional<unsigned int> parseCgroupV2CpuMax(const std::string &line)
        {
            std::istringstream in(line);
            std::string quota;
            long period = 0;
            if (!(in >> quota >> period) || quota == "max" || period <= 0)
            {
                return std::nullopt;
            }
            try
            {
                return parseCgroupV1Quota(std::stol(quota), period);
            }
            catch (...)
            {
                return std::nullopt;
            }
        }

        std::optional<unsigned int> parseCgroupV1Quota(long quotaMicros, long periodMicros)
        {
            if (quotaMicros <= 0 || periodMicros <= 0)
            {
                return std::nullopt;
            }
            const double cpus = static_cast<double>(quotaMicros) / static_cast<double>(periodMicros);
            return std::max(1u, static_cast<unsigned int>(std::ceil(cpus - 1e-9)));
        }

        unsigned int availableCpus()
        {
            {
                std::ifstream v2("/sys/fs/cgroup/cpu.max");
                std::string line;
                if (std::getline(v2, line))
                {
                    if (auto cpus = parseCgroupV2CpuMax(line))
                    {
                        return *cpus;
                    }
                }
            }
            {
                std::ifstream quota("/sys/fs/cgroup/cpu/cpu.cfs_quota_us");
                std::ifstream period("/sys/fs/cgroup/cpu/cpu.cfs_period_us");
                long q = 0;
                long p = 0;
                if (quota >> q && period >> p)
                {
                    if (auto cpus = parseCgroupV1Quota(q, p))
                    {
                        return *cpus;
                    }
                }
            }
            cpu_set_t set;
            CPU_ZERO(&set);
            if (sched_getaffinity(0, sizeof set, &set) == 0)
            {
                const int count = CPU_COUNT(&set);
                if (count > 0)
                {
                    return static_cast<unsigned int>(count);
                }
            }
            return std::max(1u, std::thread::hardware_concurrency());
        }
    }  // namespace server
}  // namespace gitstar
