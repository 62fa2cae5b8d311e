#pragma once

#include <nlohmann/json.hpp>

#include "gitstar/planner/rgp/Evaluation.h"
#include "gitstar/planner/rgp/HallOfFame.h"
#include "gitstar/planner/rgp/Individual.h"
#include "gitstar/planner/rgp/Metrics.h"
#include "gitstar/planner/rgp/Trainer.h"
#include "gitstar/planner/rgp/TrainingSet.h"

namespace gitstar
{
    namespace rgp
    {
        /** JSON forms of the trainer's data, for checkpoints and reports. Numbers round-trip exactly (nlohmann
            writes doubles with max_digits10 digits); JSON has no infinity, so non-finite numbers are written as
            the strings "inf", "-inf" and "nan". Readers throw nlohmann::json::exception or std::invalid_argument
            on malformed input. */
        nlohmann::json numberToJson(double value);
        double numberFromJson(const nlohmann::json &json);

        nlohmann::json toJson(const PerformanceMetrics &metrics);
        PerformanceMetrics metricsFromJson(const nlohmann::json &json);

        nlohmann::json toJson(const ProblemScore &score);
        ProblemScore problemScoreFromJson(const nlohmann::json &json);

        nlohmann::json toJson(const Evaluation &evaluation);
        Evaluation evaluationFromJson(const nlohmann::json &json);

        nlohmann::json toJson(const Individual &individual);
        Individual individualFromJson(const nlohmann::json &json);

        nlohmann::json toJson(const HallOfFameEntry &entry);
        HallOfFameEntry hallOfFameEntryFromJson(const nlohmann::json &json);

        nlohmann::json toJson(const GenerationStats &stats);
        GenerationStats generationStatsFromJson(const nlohmann::json &json);

        /** A problem as its label with an explicit budget, e.g. "RR-R4#1@0.2". */
        std::string problemToText(const ProblemEntry &problem);

        nlohmann::json toJson(const TrainingSet &set);
        TrainingSet trainingSetFromJson(const nlohmann::json &json);

        /** The options that shape a run (everything but where it runs and for how long). */
        nlohmann::json toJson(const TrainerOptions &options);
        /** Overwrites the shaping options in `options` with those in `json`. */
        void applyOptionsFromJson(const nlohmann::json &json, TrainerOptions &options);
    }  // namespace rgp
}  // namespace gitstar
