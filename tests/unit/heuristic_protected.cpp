// The protected, saturating operators never produce NaN or infinity, whatever goes in.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "gitstar/planner/heuristic/Heuristic.h"
#include "gitstar/planner/heuristic/Operator.h"
#include "gitstar/planner/heuristic/Parser.h"
#include "gitstar/planner/heuristic/ProtectedMath.h"

using namespace gitstar::heuristic;

namespace
{
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const double kNaN = std::numeric_limits<double>::quiet_NaN();

    std::vector<double> specialValues()
    {
        return {0.0,
                -0.0,
                1e-13,
                -1e-13,
                1e-12,
                -1e-12,
                1e-300,
                4.9e-324,
                1.0,
                -1.0,
                0.5,
                -2.5,
                1e300,
                -1e300,
                1e301,
                -1e301,
                1e308,
                -1e308,
                std::numeric_limits<double>::max(),
                kInf,
                -kInf,
                kNaN};
    }

    bool inRange(double x)
    {
        return std::isfinite(x) && std::fabs(x) <= kSaturationBound;
    }

    const Operator kUnary[] = {Operator::Log, Operator::Sqrt, Operator::Abs, Operator::Negate};
    const Operator kBinary[] = {Operator::Add,    Operator::Subtract, Operator::Multiply,
                                Operator::Divide, Operator::Min,      Operator::Max};
}  // namespace

TEST(HeuristicProtected, SaturateClampsInfinityAndMapsNaNToTheLargeEnd)
{
    EXPECT_EQ(saturate(kInf), kSaturationBound);
    EXPECT_EQ(saturate(-kInf), -kSaturationBound);
    EXPECT_EQ(saturate(kNaN), kSaturationBound);
    EXPECT_EQ(saturate(1e301), kSaturationBound);
    EXPECT_EQ(saturate(-1e301), -kSaturationBound);
    EXPECT_EQ(saturate(1e300), 1e300);
    EXPECT_EQ(saturate(-3.5), -3.5);
}

TEST(HeuristicProtected, DivideReturnsOneForTinyDenominators)
{
    EXPECT_EQ(protectedDivide(5.0, 0.0), 1.0);
    EXPECT_EQ(protectedDivide(5.0, -0.0), 1.0);
    EXPECT_EQ(protectedDivide(5.0, 9.9e-13), 1.0);
    EXPECT_EQ(protectedDivide(5.0, -9.9e-13), 1.0);
    EXPECT_EQ(protectedDivide(0.0, 0.0), 1.0);
    EXPECT_EQ(protectedDivide(6.0, 1e-12), 6e12);  // The threshold itself divides.
    EXPECT_EQ(protectedDivide(6.0, -2.0), -3.0);
    EXPECT_EQ(protectedDivide(1e300, 1e-11), kSaturationBound);
    EXPECT_EQ(protectedDivide(-1e300, 1e-11), -kSaturationBound);
    EXPECT_EQ(protectedDivide(kInf, kInf), 1.0);  // Both saturate to 1e300 first.
    EXPECT_EQ(protectedDivide(1.0, kNaN), 1e-300);
    EXPECT_EQ(protectedDivide(kNaN, 2.0), 0.5e300);
}

TEST(HeuristicProtected, LogIsZeroAtAndBelowTheThreshold)
{
    EXPECT_EQ(protectedLog(0.0), 0.0);
    EXPECT_EQ(protectedLog(-0.0), 0.0);
    EXPECT_EQ(protectedLog(-5.0), 0.0);
    EXPECT_EQ(protectedLog(1e-12), 0.0);
    EXPECT_EQ(protectedLog(-kInf), 0.0);
    EXPECT_DOUBLE_EQ(protectedLog(2e-12), std::log(2e-12));
    EXPECT_EQ(protectedLog(1.0), 0.0);
    EXPECT_DOUBLE_EQ(protectedLog(std::exp(2.0)), 2.0);
    EXPECT_DOUBLE_EQ(protectedLog(kInf), std::log(1e300));
    EXPECT_DOUBLE_EQ(protectedLog(kNaN), std::log(1e300));
}

TEST(HeuristicProtected, SqrtTakesTheMagnitude)
{
    EXPECT_EQ(protectedSqrt(9.0), 3.0);
    EXPECT_EQ(protectedSqrt(-9.0), 3.0);
    EXPECT_EQ(protectedSqrt(0.0), 0.0);
    EXPECT_FALSE(std::signbit(protectedSqrt(-0.0)));
    EXPECT_EQ(protectedSqrt(kInf), 1e150);
    EXPECT_EQ(protectedSqrt(-kInf), 1e150);
    EXPECT_EQ(protectedSqrt(kNaN), 1e150);
}

TEST(HeuristicProtected, EveryOperatorStaysFiniteOnEveryCombinationOfSpecialValues)
{
    for (const double a : specialValues())
    {
        for (const Operator op : kUnary)
        {
            EXPECT_TRUE(inRange(applyUnary(op, a))) << operatorName(op) << "(" << a << ")";
        }
        for (const double b : specialValues())
        {
            for (const Operator op : kBinary)
            {
                EXPECT_TRUE(inRange(applyBinary(op, a, b))) << a << " " << operatorName(op) << " " << b;
            }
        }
    }
}

TEST(HeuristicProtected, SaturationBoundsProductsAndSums)
{
    EXPECT_EQ(applyBinary(Operator::Multiply, 1e200, 1e200), kSaturationBound);
    EXPECT_EQ(applyBinary(Operator::Multiply, -1e200, 1e200), -kSaturationBound);
    EXPECT_EQ(applyBinary(Operator::Add, kInf, kInf), kSaturationBound);
    EXPECT_EQ(applyBinary(Operator::Subtract, kInf, kInf), 0.0);  // Both read as 1e300.
    EXPECT_EQ(applyBinary(Operator::Multiply, kInf, 0.0), 0.0);
    EXPECT_EQ(applyBinary(Operator::Min, kNaN, 3.0), 3.0);
    EXPECT_EQ(applyBinary(Operator::Max, kNaN, 3.0), kSaturationBound);
}

TEST(HeuristicProtected, CompiledProgramsStayFiniteOnInfiniteAndNaNTerminals)
{
    // Expressions that would overflow or be undefined without protection.
    const Heuristic heuristic = parseHeuristic(
        "(g_t * h_s * c_st / (e_s - e_st) + plog(dbar_t - U_s), psqrt(neg(U_t)) * N / D - w_t * 1e300, "
        "plog(0) / (g_s - g_s) * max(h_t, -1e300) * min(e_s, e_st))");
    const Program program = heuristic.compile();
    for (const double special : specialValues())
    {
        for (std::size_t which = 0; which <= kTerminalCount; ++which)
        {
            // Either one terminal is special and the rest are ordinary, or (which == kTerminalCount) all are.
            double terminals[kTerminalCount];
            for (std::size_t i = 0; i < kTerminalCount; ++i)
            {
                terminals[i] = (which == kTerminalCount || i == which) ? special : 1.5 + static_cast<double>(i);
            }
            double keys[3];
            program.evaluate(terminals, keys);
            double reference[3];
            heuristic.evaluate(terminals, reference);
            for (std::size_t k = 0; k < 3; ++k)
            {
                EXPECT_TRUE(inRange(keys[k])) << "special " << special << " at " << which << " key " << k;
                EXPECT_EQ(keys[k], reference[k]);
            }
        }
    }
}

TEST(HeuristicProtected, InfiniteTerminalReadsAsTheSaturationBound)
{
    const Program identity = parseHeuristic("(e_s, neg(e_s))").compile();
    const double terminals[kTerminalCount] = {0, 0, 0, 0, 0, kInf, 0, 0, 0, 0, 0, 0, 0};
    double keys[2];
    identity.evaluate(terminals, keys);
    EXPECT_EQ(keys[0], kSaturationBound);
    EXPECT_EQ(keys[1], -kSaturationBound);
}
