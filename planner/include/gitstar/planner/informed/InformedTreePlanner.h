#pragma once

#include <memory>
#include <string>

#include <ompl/base/Planner.h>

#include "gitstar/planner/informed/Engine.h"

namespace gitstar
{
    namespace informed
    {
        /** Adapts the Engine to ompl::base::Planner: specs, declared parameters (with EIT*'s upstream names),
            progress properties, and the solve/clear life cycle. EITstar and GITstar are thin subclasses that only
            choose the key, the forward policy and the features. */
        class InformedTreePlanner : public ompl::base::Planner
        {
        public:
            ~InformedTreePlanner() override;

            void setup() override;
            ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
            void clear() override;
            /** EIT* is single-query: a new query starts over completely. */
            void clearQuery() override;
            void getPlannerData(ompl::base::PlannerData &data) const override;

            /** c_best as an OMPL cost; safe to call from any thread. */
            ompl::base::Cost bestCost() const;

            void setBatchSize(unsigned int batchSize);
            unsigned int getBatchSize() const;
            void setRadiusFactor(double factor);
            double getRadiusFactor() const;
            void setUseKNearest(bool useKNearest);
            bool getUseKNearest() const;
            void enablePruning(bool prune);
            bool isPruningEnabled() const;
            void trackApproximateSolutions(bool track);
            bool areApproximateSolutionsTracked() const;
            void setMaxNumberOfGoals(unsigned int numGoals);
            unsigned int getMaxNumberOfGoals() const;
            void setInitialNumberOfSparseCollisionChecks(unsigned int numChecks);
            unsigned int getInitialNumberOfSparseCollisionChecks() const;
            void setConnectStartsToGoals(bool connect);
            bool getConnectStartsToGoals() const;
            /** Seed of the planner's own sampling RNG for the following problems; 0 = OMPL's process-wide seeding.
                Takes effect at the next problem (after clear() or a new problem definition). */
            void setSeed(unsigned int seed);
            unsigned int getSeed() const;

            const Engine &engine() const { return *engine_; }

        protected:
            InformedTreePlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name, ReverseKeyPtr key,
                                ForwardPolicyPtr policy, SearchFeaturesPtr features);

        private:
            std::unique_ptr<Engine> engine_;
        };
    }  // namespace informed
}  // namespace gitstar
