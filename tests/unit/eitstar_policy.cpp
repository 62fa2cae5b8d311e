#include <gtest/gtest.h>

#include <cmath>

#include "gitstar/planner/informed/EitForwardPolicy.h"

using namespace gitstar::informed;

TEST(EitstarForwardPolicy, EffortGreedyUntilFirstSolutionThenAStar)
{
    EitForwardPolicy policy;
    ForwardPolicyInputs inputs;
    inputs.dimension = 4u;
    inputs.numSamples = 1000u;
    inputs.hasSolution = false;
    EXPECT_TRUE(std::isinf(policy.inflationFactor(inputs)));
    EXPECT_DOUBLE_EQ(policy.truncationFactor(inputs), 1.0);
    inputs.hasSolution = true;
    EXPECT_DOUBLE_EQ(policy.inflationFactor(inputs), 1.0);
    EXPECT_DOUBLE_EQ(policy.truncationFactor(inputs), 1.0);
}
