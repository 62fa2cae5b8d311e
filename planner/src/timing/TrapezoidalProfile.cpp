#include "gitstar/planner/timing/TrapezoidalProfile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gitstar
{
    namespace timing
    {
        TrapezoidalProfile::TrapezoidalProfile(double distance, double maxVelocity, double maxAcceleration)
            : distance_(distance), acceleration_(maxAcceleration)
        {
            if (!std::isfinite(distance) || distance < 0.0)
            {
                throw std::invalid_argument("trapezoidal profile: distance must be finite and >= 0");
            }
            if (!std::isfinite(maxVelocity) || maxVelocity <= 0.0 || !std::isfinite(maxAcceleration) ||
                maxAcceleration <= 0.0)
            {
                throw std::invalid_argument("trapezoidal profile: bounds must be finite and positive");
            }

            // Distance covered by speeding up to the bound and braking again.
            const double rampDistance = maxVelocity * maxVelocity / maxAcceleration;
            if (distance <= rampDistance)
            {
                peakVelocity_ = std::sqrt(distance * maxAcceleration);
                accelerationEnd_ = peakVelocity_ / maxAcceleration;
                decelerationStart_ = accelerationEnd_;
            }
            else
            {
                peakVelocity_ = maxVelocity;
                accelerationEnd_ = maxVelocity / maxAcceleration;
                decelerationStart_ = accelerationEnd_ + (distance - rampDistance) / maxVelocity;
            }
            duration_ = decelerationStart_ + accelerationEnd_;
        }

        TrapezoidalProfile::Sample TrapezoidalProfile::at(double t) const
        {
            if (t <= 0.0)
            {
                return {0.0, 0.0, duration_ > 0.0 ? acceleration_ : 0.0};
            }
            if (t >= duration_)
            {
                return {distance_, 0.0, 0.0};
            }
            if (t < accelerationEnd_)
            {
                return {0.5 * acceleration_ * t * t, acceleration_ * t, acceleration_};
            }
            if (t < decelerationStart_)
            {
                const double rampUp = 0.5 * acceleration_ * accelerationEnd_ * accelerationEnd_;
                return {rampUp + peakVelocity_ * (t - accelerationEnd_), peakVelocity_, 0.0};
            }
            // Measured from the end, the braking phase mirrors the acceleration phase; this keeps the final
            // position exact.
            const double remaining = duration_ - t;
            return {std::max(0.0, distance_ - 0.5 * acceleration_ * remaining * remaining), acceleration_ * remaining,
                    -acceleration_};
        }
    }  // namespace timing
}  // namespace gitstar
