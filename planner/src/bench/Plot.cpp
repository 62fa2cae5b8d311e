#include "gitstar/planner/bench/Plot.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "gitstar/planner/bench/Statistics.h"

namespace gitstar
{
    namespace bench
    {
        namespace
        {
            /** A directory from mkdtemp, removed with its contents on destruction. */
            class TemporaryDirectory
            {
            public:
                TemporaryDirectory()
                {
                    std::string pattern = (std::filesystem::temp_directory_path() / "gitstar-plot-XXXXXX").string();
                    if (::mkdtemp(pattern.data()) == nullptr)
                    {
                        throw std::runtime_error("plot: cannot create a temporary directory");
                    }
                    path_ = pattern;
                }
                ~TemporaryDirectory()
                {
                    std::error_code ignored;
                    std::filesystem::remove_all(path_, ignored);
                }
                TemporaryDirectory(const TemporaryDirectory &) = delete;
                TemporaryDirectory &operator=(const TemporaryDirectory &) = delete;

                const std::filesystem::path &path() const { return path_; }

            private:
                std::filesystem::path path_;
            };

            /** Single-quoted for gnuplot: its single-quoted strings only need doubled quotes. */
            std::string quoted(const std::string &text)
            {
                std::string result = "'";
                for (const char c : text)
                {
                    result += c == '\'' ? std::string("''") : std::string(1u, c);
                }
                return result + "'";
            }

            /** Single-quoted for the shell. */
            std::string shellQuoted(const std::string &text)
            {
                std::string result = "'";
                for (const char c : text)
                {
                    result += c == '\'' ? std::string("'\\''") : std::string(1u, c);
                }
                return result + "'";
            }

            std::string terminal()
            {
                const bool hasCairo = std::system("gnuplot -e 'set terminal pngcairo' >/dev/null 2>&1") == 0;
                return hasCairo ? "pngcairo size 1000,800 noenhanced" : "png size 1000,800 noenhanced";
            }
        }  // namespace

        void plotCostOverTime(const std::string &pngFile, const std::string &title,
                              const std::vector<PlannerRuns> &planners, double budget)
        {
            if (planners.empty())
            {
                throw std::invalid_argument("plot: no planners to plot");
            }
            if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
            {
                throw std::runtime_error("plot: gnuplot is not installed");
            }
            const TemporaryDirectory directory;
            // Logarithmically spaced times show both the first milliseconds and the whole budget.
            std::vector<double> times;
            constexpr int samples = 200;
            for (int i = 0; i <= samples; ++i)
            {
                times.push_back(budget * std::pow(10.0, -3.0 * (1.0 - static_cast<double>(i) / samples)));
            }

            std::string costPlots;
            std::string successPlots;
            for (std::size_t p = 0u; p < planners.size(); ++p)
            {
                const std::filesystem::path data = directory.path() / ("planner" + std::to_string(p) + ".dat");
                std::ofstream out(data);
                const CostOverTime series = costOverTime(planners[p].runs, times);
                for (std::size_t i = 0u; i < times.size(); ++i)
                {
                    out << series.times[i] << ' ';
                    if (std::isfinite(series.medianCost[i]))
                    {
                        out << series.medianCost[i];
                    }
                    else
                    {
                        out << '?';
                    }
                    out << ' ' << 100.0 * series.successRate[i] << '\n';
                }
                const std::string style =
                    " with steps lw 2 lc " + std::to_string(p + 1u) + " title " + quoted(planners[p].planner);
                // gnuplot refuses a series without a single defined point, so a planner whose median never
                // became finite appears only in the success panel.
                if (std::isfinite(series.medianCost.back()))
                {
                    costPlots += (costPlots.empty() ? "" : ", ") + quoted(data.string()) + " using 1:2" + style;
                }
                successPlots += (successPlots.empty() ? "" : ", ") + quoted(data.string()) + " using 1:3" + style;
            }

            const std::filesystem::path script = directory.path() / "plot.gp";
            {
                std::ofstream out(script);
                out << "set terminal " << terminal() << "\n"
                    << "set output " << quoted(pngFile) << "\n"
                    << "set datafile missing '?'\n"
                    << "set multiplot layout 2,1 title " << quoted(title) << "\n"
                    << "set logscale x\n"
                    << "set xrange [" << times.front() << ":" << budget << "]\n"
                    << "set grid\n"
                    << "set key outside right\n"
                    << "set ylabel 'median cost'\n"
                    << "plot " << (costPlots.empty() ? "NaN title 'no planner solved in half of its runs'" : costPlots)
                    << "\n"
                    << "set xlabel 'time [s]'\n"
                    << "set ylabel 'success [%]'\n"
                    << "set yrange [0:105]\n"
                    << "plot " << successPlots << "\n"
                    << "unset multiplot\n";
            }
            const std::string command = "gnuplot " + shellQuoted(script.string()) + " 2>&1";
            if (std::system(command.c_str()) != 0)
            {
                throw std::runtime_error("plot: gnuplot failed to draw '" + pngFile + "'");
            }
        }
    }  // namespace bench
}  // namespace gitstar
