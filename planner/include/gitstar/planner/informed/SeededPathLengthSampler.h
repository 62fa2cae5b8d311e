#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/util/ProlateHyperspheroid.h>
#include <ompl/util/RandomNumbers.h>

namespace gitstar
{
    namespace informed
    {
        /** A direct informed sampler for path length in a real vector space that draws every random number from
            an RNG the caller owns. OMPL 1.5.2's samplers each keep a private RNG seeded from one process-wide
            generator, so a planner that must be reproducible inside a long-running, multi-threaded process
            (a planning server) cannot use them; this one gives the same samples for the same seed.

            The informed set is the union of one prolate hyperspheroid per start-goal pair. A draw picks an
            ellipse in proportion to its measure, samples it uniformly and keeps the point with probability 1/K
            when K ellipses contain it, so the union is sampled uniformly; when the union is larger than the
            bounds, it samples the bounds and rejects instead. */
        class SeededPathLengthSampler : public ompl::base::InformedSampler
        {
        public:
            /** Whether this sampler can serve the problem: a path-length objective in a RealVectorStateSpace. */
            static bool supports(const ompl::base::ProblemDefinitionPtr &pdef);

            /** rng must outlive the sampler. Starts and goals are copied. */
            SeededPathLengthSampler(const ompl::base::ProblemDefinitionPtr &pdef, unsigned int maxNumberCalls,
                                    const std::vector<const ompl::base::State *> &starts,
                                    const std::vector<const ompl::base::State *> &goals, ompl::RNG &rng);

            bool sampleUniform(ompl::base::State *state, const ompl::base::Cost &maxCost) override;
            bool sampleUniform(ompl::base::State *state, const ompl::base::Cost &minCost,
                               const ompl::base::Cost &maxCost) override;
            bool hasInformedMeasure() const override { return true; }
            double getInformedMeasure(const ompl::base::Cost &currentCost) const override;

        private:
            /** Sets every ellipse's diameter to maxCost and lists the ones that are not empty. */
            void prepareEllipses(double maxCost);
            double heuristicCost(const std::vector<double> &point) const;
            void drawInBounds(std::vector<double> &point);
            void copyToState(const std::vector<double> &point, ompl::base::State *state) const;
            bool inBounds(const std::vector<double> &point) const;

            ompl::RNG &rng_;
            std::vector<double> lower_;
            std::vector<double> upper_;
            double boundsMeasure_;
            std::vector<std::vector<double>> starts_;
            std::vector<std::vector<double>> goals_;
            /** One per start-goal pair, starts major. */
            std::vector<std::shared_ptr<ompl::ProlateHyperspheroid>> ellipses_;
            /** Ellipses that are not empty at preparedCost_, and the running sum of their measures. */
            std::vector<std::size_t> usable_;
            std::vector<double> cumulativeMeasure_;
            double preparedCost_{-1.0};
            std::vector<double> point_;
        };
    }  // namespace informed
}  // namespace gitstar
