#include "gitstar/planner/bench/Report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

namespace gitstar
{
    namespace bench
    {
        namespace
        {
            std::string number(double value, int precision = 4)
            {
                if (std::isinf(value))
                {
                    return value > 0.0 ? "inf" : "-inf";
                }
                std::ostringstream text;
                text << std::setprecision(precision) << value;
                return text.str();
            }

            std::string ratioText(const std::optional<double> &ratio)
            {
                return ratio ? number(*ratio, 3) : "";
            }

            nlohmann::json jsonNumber(double value)
            {
                return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
            }

            nlohmann::json jsonQuantiles(const Quantiles &q)
            {
                return {{"min", jsonNumber(q.min)}, {"median", jsonNumber(q.median)}, {"max", jsonNumber(q.max)}};
            }

            std::string triple(const Quantiles &q, int precision)
            {
                return number(q.min, precision) + " / " + number(q.median, precision) + " / " +
                       number(q.max, precision);
            }
        }  // namespace

        std::vector<std::string> speedReferencePlanners()
        {
            return {"bitstar", "abitstar", "aitstar"};
        }

        std::optional<double> initialTimeRatio(const BenchmarkReport &report, const PlannerSummary &summary)
        {
            const std::vector<std::string> references = speedReferencePlanners();
            double best = std::numeric_limits<double>::infinity();
            for (const PlannerSummary &other : report.summaries)
            {
                if (std::find(references.begin(), references.end(), other.planner) != references.end())
                {
                    best = std::min(best, other.initialTime.median);
                }
            }
            if (!std::isfinite(best) || best <= 0.0)
            {
                return std::nullopt;
            }
            return summary.initialTime.median / best;
        }

        std::string formatTable(const BenchmarkReport &report)
        {
            std::ostringstream out;
            out << report.label << " (" << report.problem << ", R^" << report.dimension << "), " << report.runs
                << " runs of " << number(report.budget)
                << (report.clock == ClockKind::PlannerCpu ? " CPU s of the planner thread" : " s") << ", resolution "
                << number(report.resolution) << ", seeds " << report.seed << ".." << report.seed + report.runs - 1u
                << "\n";
            out << "t_init, c_init, c_final: min / median / max, failed runs count as inf. ratio: median t_init / "
                   "best median t_init of bitstar, abitstar, aitstar\n";
            const int plannerWidth = 16;
            const int tripleWidth = 30;
            out << std::left << std::setw(plannerWidth) << "planner" << std::setw(9) << "success"
                << std::setw(tripleWidth) << "t_init [s]" << std::setw(tripleWidth) << "c_init"
                << std::setw(tripleWidth) << "c_final" << std::setw(14) << "checks"
                << "ratio\n";
            for (const PlannerSummary &summary : report.summaries)
            {
                const std::optional<double> ratio = initialTimeRatio(report, summary);
                out << std::left << std::setw(plannerWidth) << summary.planner << std::setw(9)
                    << (number(100.0 * summary.successRate, 3) + "%") << std::setw(tripleWidth)
                    << triple(summary.initialTime, 3) << std::setw(tripleWidth) << triple(summary.initialCost, 4)
                    << std::setw(tripleWidth) << triple(summary.finalCost, 4) << std::setw(14)
                    << number(summary.meanCollisionChecks, 4) << (ratio ? number(*ratio, 3) : "-") << "\n";
            }
            return out.str();
        }

        std::string formatCsv(const BenchmarkReport &report)
        {
            std::ostringstream out;
            out << "problem,dim,time,runs,resolution,seed,planner,success,t_init_min,t_init_median,t_init_max,"
                   "c_init_min,c_init_median,c_init_max,c_final_min,c_final_median,c_final_max,collision_checks,"
                   "t_init_ratio\n";
            for (const PlannerSummary &s : report.summaries)
            {
                out << report.problem << ',' << report.dimension << ',' << number(report.budget, 6) << ','
                    << report.runs << ',' << number(report.resolution, 6) << ',' << report.seed << ',' << s.planner
                    << ',' << number(s.successRate, 6);
                for (const Quantiles &q : {s.initialTime, s.initialCost, s.finalCost})
                {
                    out << ',' << number(q.min, 9) << ',' << number(q.median, 9) << ',' << number(q.max, 9);
                }
                out << ',' << number(s.meanCollisionChecks, 12) << ',' << ratioText(initialTimeRatio(report, s))
                    << '\n';
            }
            return out.str();
        }

        std::string formatJson(const BenchmarkReport &report)
        {
            nlohmann::json results = nlohmann::json::array();
            for (const PlannerSummary &s : report.summaries)
            {
                const std::optional<double> ratio = initialTimeRatio(report, s);
                results.push_back({{"planner", s.planner},
                                   {"success", s.successRate},
                                   {"t_init", jsonQuantiles(s.initialTime)},
                                   {"c_init", jsonQuantiles(s.initialCost)},
                                   {"c_final", jsonQuantiles(s.finalCost)},
                                   {"collision_checks", s.meanCollisionChecks},
                                   {"t_init_ratio", ratio ? jsonNumber(*ratio) : nlohmann::json(nullptr)}});
            }
            const nlohmann::json document{
                {"problem", report.problem}, {"label", report.label},       {"dim", report.dimension},
                {"time", report.budget},     {"runs", report.runs},         {"resolution", report.resolution},
                {"seed", report.seed},       {"instance", report.instance}, {"clock", toString(report.clock)},
                {"results", results}};
            return document.dump(2) + "\n";
        }
    }  // namespace bench
}  // namespace gitstar
