// Worker count from the cgroup CPU quota.
#include <gtest/gtest.h>

#include "gitstar/server/CpuQuota.h"

using namespace gitstar::server;

TEST(ServiceCpuQuota, CgroupV2)
{
    EXPECT_FALSE(parseCgroupV2CpuMax("max 100000").has_value());
    EXPECT_EQ(parseCgroupV2CpuMax("200000 100000"), 2u);
    EXPECT_EQ(parseCgroupV2CpuMax("150000 100000"), 2u);
    EXPECT_EQ(parseCgroupV2CpuMax("50000 100000"), 1u);
    EXPECT_FALSE(parseCgroupV2CpuMax("garbage").has_value());
    EXPECT_FALSE(parseCgroupV2CpuMax("").has_value());
}

TEST(ServiceCpuQuota, CgroupV1)
{
    EXPECT_FALSE(parseCgroupV1Quota(-1, 100000).has_value());
    EXPECT_EQ(parseCgroupV1Quota(400000, 100000), 4u);
    EXPECT_EQ(parseCgroupV1Quota(10000, 100000), 1u);
}

TEST(ServiceCpuQuota, AvailableIsAtLeastOne)
{
    EXPECT_GE(availableCpus(), 1u);
}
