#pragma once

#include <cmath>

namespace gitstar
{
    namespace heuristic
    {
        /** Every value a G-heuristic computes lies in [-kSaturationBound, kSaturationBound]. The bound is far
            below DBL_MAX, so the sum or difference of two saturated values is a finite double and a product is at
            worst ±inf, which saturate() folds back; so nothing can ever become NaN. */
        constexpr double kSaturationBound = 1e300;

        /** Arguments whose magnitude is below this are treated as zero by the protected operators. */
        constexpr double kProtectionThreshold = 1e-12;

        /** Maps any double into [-kSaturationBound, kSaturationBound]: ±inf and out-of-range values go to the
            nearer bound, NaN goes to +kSaturationBound. NaN maps to the *large* end because keys are minimised:
            an undefined value must sort last, never first. Terminals pass through this on input (the engine feeds
            +inf for unknown efforts, which therefore reads as 1e300), and so does every operator's result. */
        inline double saturate(double x)
        {
            // Written as a min then a max so that it compiles to two branch-free instructions (minsd, maxsd):
            // saturation sits on the dependency chain of every operator. The first comparison is false for NaN,
            // which therefore becomes the upper bound.
            const double below = x < kSaturationBound ? x : kSaturationBound;
            return below > -kSaturationBound ? below : -kSaturationBound;
        }

        /** The operator kernels for already saturated arguments. The evaluator calls these directly because every
            value it holds is saturated; everyone else should use the total functions below. */
        namespace saturated
        {
            inline double add(double a, double b)
            {
                return saturate(a + b);
            }

            inline double subtract(double a, double b)
            {
                return saturate(a - b);
            }

            inline double multiply(double a, double b)
            {
                return saturate(a * b);
            }

            /** 1 when |b| < kProtectionThreshold, else a / b. Returning 1 (rather than 0 or a) keeps x / x == 1
                for every x, which simplify() relies on. */
            inline double divide(double a, double b)
            {
                if (std::fabs(b) < kProtectionThreshold)
                {
                    return 1.0;
                }
                return saturate(a / b);
            }

            /** 0 for x <= kProtectionThreshold (so for all negative arguments), else log(x); the result lies in
                about [-27.7, 690.8]. */
            inline double log(double x)
            {
                if (x <= kProtectionThreshold)
                {
                    return 0.0;
                }
                return std::log(x);
            }

            /** sqrt(|x|): the magnitude (rather than 0 for negatives) keeps the function continuous and even. */
            inline double sqrt(double x)
            {
                return std::sqrt(std::fabs(x));
            }

            inline double abs(double x)
            {
                return std::fabs(x);
            }

            inline double negate(double x)
            {
                return -x;
            }

            /** min and max return the first argument on ties (which only matters for the sign of a zero). */
            inline double min(double a, double b)
            {
                return b < a ? b : a;
            }

            inline double max(double a, double b)
            {
                return a < b ? b : a;
            }
        }  // namespace saturated

        /** Protected division on any doubles: the arguments are saturated, then 1 if |b| < 1e-12, else a / b
            saturated. */
        inline double protectedDivide(double a, double b)
        {
            return saturated::divide(saturate(a), saturate(b));
        }

        /** Protected natural logarithm on any double: 0 for arguments <= 1e-12, else log of the saturated
            argument (so +inf and NaN, which saturate to 1e300, give log(1e300) ~ 690.8). */
        inline double protectedLog(double x)
        {
            return saturated::log(saturate(x));
        }

        /** Protected square root on any double: sqrt(|saturate(x)|). */
        inline double protectedSqrt(double x)
        {
            return saturated::sqrt(saturate(x));
        }
    }  // namespace heuristic
}  // namespace gitstar
