#include "gitstar/planner/heuristic/NativeKernels.h"

#include "gitstar/planner/heuristic/Builtins.h"
#include "gitstar/planner/heuristic/NamedConstant.h"
#include "gitstar/planner/heuristic/ProtectedMath.h"

namespace gitstar
{
    namespace heuristic
    {
        namespace
        {
            double read(const double *terminals, Terminal terminal)
            {
                return saturate(terminals[index(terminal)]);
            }

            /** (h_s + c_st + g_t, h_s + c_st, e_s + e_st + dbar_t) */
            void eitKernel(const double *terminals, double *keysOut)
            {
                namespace k = saturated;
                const double hs = read(terminals, Terminal::CostToGoSource);
                const double cst = read(terminals, Terminal::EdgeCost);
                const double gt = read(terminals, Terminal::CostToComeTarget);
                const double es = read(terminals, Terminal::EffortToGoSource);
                const double est = read(terminals, Terminal::EdgeEffort);
                const double dt = read(terminals, Terminal::EffortToComeTarget);
                const double hsPlusC = k::add(hs, cst);
                keysOut[0] = k::add(hsPlusC, gt);
                keysOut[1] = hsPlusC;
                keysOut[2] = k::add(k::add(es, est), dt);
            }

            /** ((g_t - pi) * plog(1 + abs(U_t - U_s)) / (1 + w_t), psqrt(e_s + e_st) * plog(dbar_t)) */
            void paperKernel(const double *terminals, double *keysOut)
            {
                namespace k = saturated;
                const double gt = read(terminals, Terminal::CostToComeTarget);
                const double us = read(terminals, Terminal::PotentialSource);
                const double ut = read(terminals, Terminal::PotentialTarget);
                const double wt = read(terminals, Terminal::ImportanceTarget);
                const double es = read(terminals, Terminal::EffortToGoSource);
                const double est = read(terminals, Terminal::EdgeEffort);
                const double dt = read(terminals, Terminal::EffortToComeTarget);
                const double pi = namedConstantValue(NamedConstant::Pi);
                const double potential = k::log(k::add(1.0, k::abs(k::subtract(ut, us))));
                keysOut[0] = k::divide(k::multiply(k::subtract(gt, pi), potential), k::add(1.0, wt));
                keysOut[1] = k::multiply(k::sqrt(k::add(es, est)), k::log(dt));
            }

            bool matches(const std::vector<Expression> &components, const char *builtin)
            {
                return builtinHeuristic(builtin).components() == components;
            }
        }  // namespace

        NativeKernel findNativeKernel(const std::vector<Expression> &components)
        {
            if (matches(components, "paper"))
            {
                return &paperKernel;
            }
            if (matches(components, "eit"))
            {
                return &eitKernel;
            }
            return nullptr;
        }
    }  // namespace heuristic
}  // namespace gitstar
