#include "gitstar/planner/robot/StepMotionValidator.h"

#include <cmath>
#include <stdexcept>

namespace gitstar
{
    namespace robot
    {
        StepMotionValidator::StepMotionValidator(const ompl::base::SpaceInformationPtr &si, DisplacementBound bound,
                                                 double resolution)
            : ompl::base::MotionValidator(si), bound_(std::move(bound)), resolution_(resolution)
        {
            if (!(resolution > 0.0))
            {
                throw std::invalid_argument("motion validator: resolution must be positive");
            }
        }

        unsigned int StepMotionValidator::stepCount(const ompl::base::State *s1, const ompl::base::State *s2) const
        {
            const double steps = std::ceil(bound_(s1, s2) / resolution_);
            // A guard against absurd bounds; 1e7 steps is far beyond any useful motion.
            return static_cast<unsigned int>(std::min(std::max(steps, 1.0), 1e7));
        }

        bool StepMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
        {
            if (!si_->isValid(s2))
            {
                ++invalid_;
                return false;
            }
            const unsigned int n = stepCount(s1, s2);
            if (n > 1)
            {
                ompl::base::State *probe = si_->allocState();
                // Visit 1..n-1 coarse to fine: odd multiples of each power-of-two stride, largest stride first.
                unsigned int stride = 1;
                while (stride * 2 < n)
                {
                    stride *= 2;
                }
                bool valid = true;
                for (; stride >= 1 && valid; stride /= 2)
                {
                    for (unsigned int i = stride; i < n; i += 2 * stride)
                    {
                        si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(i) / n, probe);
                        if (!si_->isValid(probe))
                        {
                            valid = false;
                            break;
                        }
                    }
                }
                si_->freeState(probe);
                if (!valid)
                {
                    ++invalid_;
                    return false;
                }
            }
            ++valid_;
            return true;
        }

        bool StepMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                              std::pair<ompl::base::State *, double> &lastValid) const
        {
            const unsigned int n = stepCount(s1, s2);
            ompl::base::State *probe = si_->allocState();
            for (unsigned int i = 1; i <= n; ++i)
            {
                si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(i) / n, probe);
                if (!si_->isValid(probe))
                {
                    lastValid.second = static_cast<double>(i - 1) / n;
                    if (lastValid.first != nullptr)
                    {
                        si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
                    }
                    si_->freeState(probe);
                    ++invalid_;
                    return false;
                }
            }
            si_->freeState(probe);
            ++valid_;
            return true;
        }
    }  // namespace robot
}  // namespace gitstar
