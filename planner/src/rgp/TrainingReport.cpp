#include "gitstar/planner/rgp/TrainingReport.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "gitstar/planner/rgp/Json.h"

namespace gitstar
{
    namespace rgp
    {
        namespace
        {
            std::string number(double value, int precision = 6)
            {
                if (std::isnan(value))
                {
                    return "nan";
                }
                if (std::isinf(value))
                {
                    return value > 0.0 ? "inf" : "-inf";
                }
                char text[64];
                std::snprintf(text, sizeof(text), "%.*f", precision, value);
                return text;
            }

            std::ofstream openForWriting(const std::string &path)
            {
                const std::filesystem::path target(path);
                if (target.has_parent_path())
                {
                    std::filesystem::create_directories(target.parent_path());
                }
                std::ofstream file(path, std::ios::trunc);
                if (!file)
                {
                    throw std::runtime_error("cannot write '" + path + "'");
                }
                return file;
            }

            /** Closes a popen() stream; the exit status is read by the caller through close(). */
            struct PipeCloser
            {
                void operator()(FILE *pipe) const
                {
                    if (pipe != nullptr)
                    {
                        pclose(pipe);
                    }
                }
            };

            std::string duration(double seconds)
            {
                if (!(seconds >= 0.0) || std::isinf(seconds))
                {
                    return "?";
                }
                const auto total = static_cast<long long>(std::llround(seconds));
                char text[32];
                if (total >= 3600)
                {
                    std::snprintf(text, sizeof(text), "%lldh%02lldm", total / 3600, (total % 3600) / 60);
                }
                else
                {
                    std::snprintf(text, sizeof(text), "%lldm%02llds", total / 60, total % 60);
                }
                return text;
            }

            nlohmann::json referenceJson(const ReferenceResult &reference)
            {
                nlohmann::json out = {{"name", reference.name},
                                      {"heuristic", reference.heuristic},
                                      {"training", toJson(reference.training)}};
                if (reference.validation)
                {
                    out["validation"] = toJson(*reference.validation);
                }
                return out;
            }
        }  // namespace

        void writeBestHeuristic(const std::string &path, const TrainingResult &result, const std::string &command)
        {
            std::ofstream file = openForWriting(path);
            file << "# G-heuristic found by gitstar-train (reinforced genetic programming; lower fitness is better)\n";
            file << "# origin: " << result.origin << "\n";
            file << "# finalist fitness: " << number(result.finalist.fitness, 3) << " over " << result.finalist.runs
                 << " runs per training problem\n";
            if (result.validation)
            {
                file << "# validation fitness: " << number(result.validation->fitness, 3) << "\n";
            }
            for (const ReferenceResult &reference : result.references)
            {
                file << "# reference " << reference.name << ": training " << number(reference.training.fitness, 3);
                if (reference.validation)
                {
                    file << ", validation " << number(reference.validation->fitness, 3);
                }
                file << "\n";
            }
            file << "# command: " << command << "\n";
            file << result.best.toString() << "\n";
        }

        void writeFitnessCsv(const std::string &path, const std::vector<GenerationStats> &history)
        {
            std::ofstream file = openForWriting(path);
            file << "generation,runs,train_min,train_mean,train_max,validation_min,validation_mean,validation_max,"
                    "evaluated,stopped_early,failed,seconds,best\n";
            for (const GenerationStats &stats : history)
            {
                std::string best = stats.best;
                for (char &c : best)
                {
                    c = c == '"' ? '\'' : c;
                }
                file << stats.generation << ',' << stats.runs << ',' << number(stats.trainMin) << ','
                     << number(stats.trainMean) << ',' << number(stats.trainMax) << ',' << number(stats.validationMin)
                     << ',' << number(stats.validationMean) << ',' << number(stats.validationMax) << ','
                     << stats.evaluated << ',' << stats.stoppedEarly << ',' << stats.failed << ','
                     << number(stats.seconds, 3) << ",\"" << best << "\"\n";
            }
        }

        bool writeFitnessPlot(const std::string &csvPath, const std::string &pngPath)
        {
            std::unique_ptr<FILE, PipeCloser> pipe(popen("gnuplot 2>/dev/null", "w"));
            if (!pipe)
            {
                return false;
            }
            std::ostringstream script;
            script << "set terminal pngcairo size 900,540\n"
                   << "set output '" << pngPath << "'\n"
                   << "set datafile separator ','\n"
                   << "set datafile missing 'nan'\n"
                   << "set key autotitle columnhead top right\n"
                   << "set title 'RGP fitness over generations (lower is better; EIT* scores about 800)'\n"
                   << "set xlabel 'generation'\nset ylabel 'fitness'\nset grid\n"
                   << "plot '" << csvPath << "' using 1:3 with linespoints lw 2 title 'train min', "
                   << "'' using 1:4 with lines lw 2 title 'train mean', "
                   << "'' using 1:5 with lines dt 2 title 'train max', "
                   << "'' using 1:6 with linespoints lw 2 title 'validation min', "
                   << "'' using 1:7 with lines title 'validation mean'\n";
            const std::string text = script.str();
            std::fwrite(text.data(), 1u, text.size(), pipe.get());
            const int status = pclose(pipe.release());
            if (status != 0 || !std::filesystem::exists(pngPath))
            {
                std::error_code ignored;
                std::filesystem::remove(pngPath, ignored);
                return false;
            }
            return true;
        }

        void writeHallOfFame(const std::string &path, const HallOfFame &hallOfFame, const TrainingResult &result)
        {
            nlohmann::json members = nlohmann::json::array();
            for (const HallOfFameEntry &entry : hallOfFame.entries())
            {
                members.push_back(toJson(entry));
            }
            nlohmann::json finalists = nlohmann::json::array();
            for (const ReferenceResult &finalist : result.finalists)
            {
                finalists.push_back(referenceJson(finalist));
            }
            nlohmann::json references = nlohmann::json::array();
            for (const ReferenceResult &reference : result.references)
            {
                references.push_back(referenceJson(reference));
            }
            nlohmann::json winner = {{"heuristic", result.best.toString()},
                                     {"origin", result.origin},
                                     {"finalist", toJson(result.finalist)}};
            if (result.validation)
            {
                winner["validation"] = toJson(*result.validation);
            }
            std::ofstream file = openForWriting(path);
            file << nlohmann::json{{"winner", winner},
                                   {"hall_of_fame", members},
                                   {"finalists", finalists},
                                   {"references", references},
                                   {"generations_completed", result.generationsCompleted},
                                   {"stopped_by_budget", result.stoppedByBudget}}
                        .dump(2)
                 << '\n';
        }

        std::string progressLine(const GenerationStats &stats, std::size_t generations, double etaSeconds)
        {
            std::string line = "gen " + std::to_string(stats.generation + 1u) + "/" + std::to_string(generations) +
                               "  best " + number(stats.trainMin, 2) + "  mean " + number(stats.trainMean, 2);
            if (!std::isnan(stats.validationMin))
            {
                line += "  val " + number(stats.validationMin, 2);
            }
            line += "  evaluated " + std::to_string(stats.evaluated) + " (" + std::to_string(stats.stoppedEarly) +
                    " stopped early, " + std::to_string(stats.failed) + " failed)  runs " + std::to_string(stats.runs) +
                    "  " + number(stats.seconds, 1) + " s  ETA " + duration(etaSeconds);
            return line;
        }
    }  // namespace rgp
}  // namespace gitstar
