#pragma once

#include <string>
#include <vector>

#include "gitstar/planner/rgp/HallOfFame.h"
#include "gitstar/planner/rgp/Trainer.h"

namespace gitstar
{
    namespace rgp
    {
        /** The winner as a file GIT* loads (heuristic::loadHeuristic()): '#' comment lines with its fitness,
            validation fitness and the command that trained it, then the canonical heuristic text. */
        void writeBestHeuristic(const std::string &path, const TrainingResult &result, const std::string &command);

        /** The fitness log: one row per generation with min, mean and max training and validation fitness.
            Columns: generation, runs, train_min, train_mean, train_max, validation_min, validation_mean,
            validation_max, evaluated, stopped_early, failed, seconds, best. Unmeasured values are "nan". */
        void writeFitnessCsv(const std::string &path, const std::vector<GenerationStats> &history);

        /** Plots a fitness CSV as a PNG with gnuplot (fitness over generations, like the paper's figure).
            Returns false, leaving no file, if gnuplot is missing or fails; training results never depend on it. */
        bool writeFitnessPlot(const std::string &csvPath, const std::string &pngPath);

        /** The hall of fame with each member's per-problem metrics and scores, plus the finalists, the
            references and the winner's validation. */
        void writeHallOfFame(const std::string &path, const HallOfFame &hallOfFame, const TrainingResult &result);

        /** "gen 3/15  best 781.2  mean 845.1  val 790.0  evaluated 40  12.3 s  ETA 2m30s". */
        std::string progressLine(const GenerationStats &stats, std::size_t generations, double etaSeconds);
    }  // namespace rgp
}  // namespace gitstar
