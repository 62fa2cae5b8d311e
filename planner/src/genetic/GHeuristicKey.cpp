#include "gitstar/planner/genetic/GHeuristicKey.h"

namespace gitstar
{
    namespace genetic
    {
        GHeuristicKey::GHeuristicKey(const heuristic::Heuristic &heuristic)
            : heuristic_(heuristic), program_(heuristic.compile()), name_("gitstar:" + heuristic.toString())
        {
        }

        void GHeuristicKey::setHeuristic(const heuristic::Heuristic &heuristic)
        {
            program_ = heuristic.compile();
            heuristic_ = heuristic;
            name_ = "gitstar:" + heuristic.toString();
        }

        bool GHeuristicKey::readsPotential() const
        {
            return program_.terminalsUsed().needsPotential();
        }

        bool GHeuristicKey::readsImportance() const
        {
            return program_.terminalsUsed().needsImportance();
        }

        void GHeuristicKey::compute(const informed::ReverseEdgeTerms &terms, informed::ReverseKeyValue &key) const
        {
            using heuristic::index;
            using heuristic::Terminal;
            double terminals[heuristic::kTerminalCount];
            terminals[index(Terminal::CostToComeSource)] = terms.sourceCostToCome;
            terminals[index(Terminal::CostToComeTarget)] = terms.targetCostToCome;
            terminals[index(Terminal::CostToGoSource)] = terms.sourceCostToGo;
            terminals[index(Terminal::CostToGoTarget)] = terms.targetCostToGo;
            terminals[index(Terminal::EdgeCost)] = terms.edgeCost;
            terminals[index(Terminal::EffortToGoSource)] = terms.sourceEffortToGo;
            terminals[index(Terminal::EdgeEffort)] = terms.edgeEffort;
            terminals[index(Terminal::EffortToComeTarget)] = terms.targetEffortToCome;
            terminals[index(Terminal::PotentialSource)] = terms.sourcePotential;
            terminals[index(Terminal::PotentialTarget)] = terms.targetPotential;
            terminals[index(Terminal::ImportanceTarget)] = terms.targetImportance;
            terminals[index(Terminal::Dimension)] = terms.dimension;
            terminals[index(Terminal::SampleCount)] = terms.numSamples;
            key = {0.0, 0.0, 0.0};
            program_.evaluate(terminals, key.data());
        }

        unsigned int GHeuristicKey::numComponents() const
        {
            return static_cast<unsigned int>(program_.componentCount());
        }

        bool GHeuristicKey::needsPotential() const
        {
            return true;
        }

        bool GHeuristicKey::needsImportance() const
        {
            return true;
        }

        std::string GHeuristicKey::name() const
        {
            return name_;
        }
    }  // namespace genetic
}  // namespace gitstar
