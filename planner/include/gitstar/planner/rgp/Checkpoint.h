#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "gitstar/planner/rgp/Trainer.h"
#include "gitstar/planner/rgp/TrainingSet.h"

namespace gitstar
{
    namespace rgp
    {
        /** A training run frozen after one generation: the options that shape it, the problem set, and the full
            trainer state (population with fitness, RNG state, log, hall of fame, fitness and baseline caches).
            Loading it and calling Trainer::resume() continues the run exactly as if it had not stopped. */
        struct Checkpoint
        {
            TrainerOptions options;
            TrainingSet trainingSet;
            TrainerState state;

            nlohmann::json toJson() const;
            static Checkpoint fromJson(const nlohmann::json &json);

            /** Writes atomically (a temporary file, then a rename), so a crash never leaves half a checkpoint. */
            void save(const std::string &path) const;

            /** Throws std::runtime_error naming the file if it cannot be read or parsed. */
            static Checkpoint load(const std::string &path);
        };

        /** File name of generation g's checkpoint, e.g. "generation_007.json". */
        std::string checkpointFileName(std::size_t generation);

        /** The newest checkpoint under `directory`: the directory itself, its "checkpoints" subdirectory, or a
            checkpoint file given directly. Throws std::runtime_error if there is none. */
        std::string latestCheckpoint(const std::string &directory);
    }  // namespace rgp
}  // namespace gitstar
