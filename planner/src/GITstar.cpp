#include "gitstar/planner/GITstar.h"

#include <stdexcept>

#include "gitstar/planner/features/GitSearchFeatures.h"
#include "gitstar/planner/genetic/AdaptiveForwardPolicy.h"
#include "gitstar/planner/genetic/GHeuristicKey.h"
#include "gitstar/planner/heuristic/HeuristicLoader.h"
#include "gitstar/planner/heuristic/Parser.h"

namespace gitstar
{
    /** The engine owns the key and the policy; GITstar keeps plain pointers to reconfigure them between queries. */
    struct GITstar::Components
    {
        std::unique_ptr<genetic::GHeuristicKey> key;
        std::unique_ptr<genetic::AdaptiveForwardPolicy> policy;
        std::shared_ptr<features::GitSearchFeatures> features;
        genetic::GHeuristicKey *keyView{nullptr};
        genetic::AdaptiveForwardPolicy *policyView{nullptr};

        Components(const ompl::base::SpaceInformationPtr &si, const std::string &heuristic)
            : key(std::make_unique<genetic::GHeuristicKey>(resolveHeuristic(heuristic))),
              policy(std::make_unique<genetic::AdaptiveForwardPolicy>(true, true)),
              features(std::make_shared<features::GitSearchFeatures>(si, std::nullopt, false)),
              keyView(key.get()),
              policyView(policy.get())
        {
        }
    };

    GITstar::GITstar(const ompl::base::SpaceInformationPtr &si, const std::string &heuristic)
        : GITstar(si, Components(si, heuristic), heuristic)
    {
    }

    GITstar::GITstar(const ompl::base::SpaceInformationPtr &si, Components components, const std::string &heuristic)
        : informed::InformedTreePlanner(si, "GITstar", std::move(components.key), std::move(components.policy),
                                        components.features),
          key_(components.keyView),
          policy_(components.policyView),
          features_(components.features),
          heuristicArgument_(heuristic)
    {
        declareParam<std::string>("heuristic", this, &GITstar::setHeuristic, &GITstar::getHeuristic);
        declareParam<bool>("use_potential_field", this, &GITstar::setUsePotentialField, &GITstar::getUsePotentialField,
                           "0,1");
        declareParam<bool>("use_dynamic_importance", this, &GITstar::setUseDynamicImportance,
                           &GITstar::getUseDynamicImportance, "0,1");
        declareParam<bool>("use_adaptive_inflation", this, &GITstar::setUseAdaptiveInflation,
                           &GITstar::getUseAdaptiveInflation, "0,1");
        declareParam<bool>("use_adaptive_truncation", this, &GITstar::setUseAdaptiveTruncation,
                           &GITstar::getUseAdaptiveTruncation, "0,1");
        declareParam<double>("potential_radius", this, &GITstar::setPotentialRadius, &GITstar::getPotentialRadius,
                             "0.0:0.01:10.0");
        declareParam<double>("potential_min_distance", this, &GITstar::setPotentialMinDistance,
                             &GITstar::getPotentialMinDistance, "0.0:0.000001:1.0");
        declareParam<double>("attractive_gain", this, &GITstar::setAttractiveGain, &GITstar::getAttractiveGain,
                             "0.0:0.1:100.0");
        declareParam<double>("repulsive_gain", this, &GITstar::setRepulsiveGain, &GITstar::getRepulsiveGain,
                             "0.0:0.1:100.0");
        reconfigure();
    }

    GITstar::~GITstar() = default;

    heuristic::Heuristic GITstar::resolveHeuristic(const std::string &heuristic)
    {
        try
        {
            return heuristic::loadHeuristic(heuristic);
        }
        catch (const std::invalid_argument &notNameOrFile)
        {
            // Not a built-in and not a file: it may be heuristic text itself. Only text that looks like an
            // expression is reported as a parse error; anything else keeps the name/file message.
            if (heuristic.find_first_of("()+-*/,") == std::string::npos)
            {
                throw;
            }
            try
            {
                return heuristic::Heuristic::parse(heuristic);
            }
            catch (const std::invalid_argument &parseError)
            {
                throw std::invalid_argument("heuristic '" + heuristic +
                                            "' is not a built-in, a file or valid text: " + parseError.what());
            }
        }
    }

    void GITstar::reconfigure()
    {
        // Features that the current heuristic does not read are not maintained at all.
        std::optional<features::PotentialFieldParameters> potential;
        if (usePotentialField_ && key_->readsPotential())
        {
            potential = potentialParameters_;
        }
        features_->configure(si_, potential, useDynamicImportance_ && key_->readsImportance());
        clear();
    }

    ompl::base::PlannerStatus GITstar::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        if (pdef_ && pdef_->getStartStateCount() > 0u)
        {
            features_->setAnchor(pdef_->getStartState(0u));
        }
        return informed::InformedTreePlanner::solve(ptc);
    }

    void GITstar::setHeuristic(const std::string &heuristic)
    {
        key_->setHeuristic(resolveHeuristic(heuristic));
        heuristicArgument_ = heuristic;
        reconfigure();
    }

    std::string GITstar::getHeuristic() const
    {
        return heuristicArgument_;
    }

    const heuristic::Heuristic &GITstar::heuristic() const
    {
        return key_->heuristic();
    }

    void GITstar::setUsePotentialField(bool use)
    {
        usePotentialField_ = use;
        reconfigure();
    }

    bool GITstar::getUsePotentialField() const
    {
        return usePotentialField_;
    }

    void GITstar::setUseDynamicImportance(bool use)
    {
        useDynamicImportance_ = use;
        reconfigure();
    }

    bool GITstar::getUseDynamicImportance() const
    {
        return useDynamicImportance_;
    }

    void GITstar::setUseAdaptiveInflation(bool use)
    {
        policy_->setAdaptiveInflation(use);
        clear();
    }

    bool GITstar::getUseAdaptiveInflation() const
    {
        return policy_->adaptiveInflation();
    }

    void GITstar::setUseAdaptiveTruncation(bool use)
    {
        policy_->setAdaptiveTruncation(use);
        clear();
    }

    bool GITstar::getUseAdaptiveTruncation() const
    {
        return policy_->adaptiveTruncation();
    }

    void GITstar::setPotentialRadius(double radius)
    {
        potentialParameters_.influenceRadius = radius;
        reconfigure();
    }

    double GITstar::getPotentialRadius() const
    {
        return potentialParameters_.influenceRadius;
    }

    void GITstar::setPotentialMinDistance(double distance)
    {
        potentialParameters_.minimumDistance = distance;
        reconfigure();
    }

    double GITstar::getPotentialMinDistance() const
    {
        return potentialParameters_.minimumDistance;
    }

    void GITstar::setAttractiveGain(double gain)
    {
        potentialParameters_.attractiveGain = gain;
        reconfigure();
    }

    double GITstar::getAttractiveGain() const
    {
        return potentialParameters_.attractiveGain;
    }

    void GITstar::setRepulsiveGain(double gain)
    {
        potentialParameters_.repulsiveGain = gain;
        reconfigure();
    }

    double GITstar::getRepulsiveGain() const
    {
        return potentialParameters_.repulsiveGain;
    }
}  // namespace gitstar
