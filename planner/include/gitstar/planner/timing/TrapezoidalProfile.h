#pragma once

namespace gitstar
{
    namespace timing
    {
        /** The fastest rest-to-rest motion of one coordinate over a distance, under a speed and an acceleration
            bound: accelerate at the bound, cruise at the speed bound, decelerate at the bound. When the distance
            is too short to reach the speed bound, the cruise phase vanishes and the profile is a triangle. */
        class TrapezoidalProfile
        {
        public:
            /** Position, velocity and acceleration at one instant. */
            struct Sample
            {
                double position;
                double velocity;
                double acceleration;
            };

            /** Throws std::invalid_argument unless distance >= 0 and both bounds are finite and positive. */
            TrapezoidalProfile(double distance, double maxVelocity, double maxAcceleration);

            /** Total time of the motion. */
            double duration() const { return duration_; }

            /** The instant the acceleration phase ends. */
            double accelerationEnd() const { return accelerationEnd_; }

            /** The instant the deceleration phase begins; equals accelerationEnd() for a triangle. */
            double decelerationStart() const { return decelerationStart_; }

            /** The highest speed reached, at most the speed bound. */
            double peakVelocity() const { return peakVelocity_; }

            /** The state at time t, clamped to [0, duration()]. Each phase is closed on the left, so t =
                accelerationEnd() reports the cruise (or deceleration) acceleration; t >= duration() is at rest. */
            Sample at(double t) const;

        private:
            double distance_;
            double acceleration_;
            double peakVelocity_;
            double accelerationEnd_;
            double decelerationStart_;
            double duration_;
        };
    }  // namespace timing
}  // namespace gitstar
