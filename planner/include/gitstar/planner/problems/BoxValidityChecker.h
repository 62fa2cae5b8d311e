#pragma once

#include <memory>

#include <ompl/base/StateValidityChecker.h>

#include "gitstar/planner/problems/BoxWorld.h"

namespace gitstar
{
    namespace problems
    {
        /** OMPL's view of a BoxWorld, for RealVectorStateSpace states of the world's dimension. */
        class BoxValidityChecker : public ompl::base::StateValidityChecker
        {
        public:
            BoxValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const BoxWorld> world);

            bool isValid(const ompl::base::State *state) const override;

            const BoxWorld &world() const { return *world_; }

        private:
            std::shared_ptr<const BoxWorld> world_;
        };
    }  // namespace problems
}  // namespace gitstar
