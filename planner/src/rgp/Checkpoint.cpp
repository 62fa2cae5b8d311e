#include "gitstar/planner/rgp/Checkpoint.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "gitstar/planner/rgp/Json.h"

namespace gitstar
{
    namespace rgp
    {
        namespace fs = std::filesystem;
        using nlohmann::json;

        namespace
        {
            constexpr const char *kFormat = "gitstar-rgp-checkpoint";
            constexpr int kVersion = 1;

            std::string hexHash(std::uint64_t hash)
            {
                char text[17];
                std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(hash));
                return text;
            }

            std::uint64_t parseHexHash(const std::string &text)
            {
                std::size_t used = 0u;
                const unsigned long long value = std::stoull(text, &used, 16);
                if (used != text.size())
                {
                    throw std::invalid_argument("bad hash '" + text + "'");
                }
                return static_cast<std::uint64_t>(value);
            }
        }  // namespace

        json Checkpoint::toJson() const
        {
            json population = json::array();
            for (const Individual &individual : state.population)
            {
                population.push_back(rgp::toJson(individual));
            }
            json history = json::array();
            for (const GenerationStats &stats : state.history)
            {
                history.push_back(rgp::toJson(stats));
            }
            json hallOfFame = json::array();
            for (const HallOfFameEntry &entry : state.hallOfFame.entries())
            {
                hallOfFame.push_back(rgp::toJson(entry));
            }
            json cache = json::array();
            for (const auto &[key, entry] : state.cache.entries())
            {
                cache.push_back({{"hash", hexHash(key.first)},
                                 {"context", key.second},
                                 {"heuristic", entry.text},
                                 {"evaluation", rgp::toJson(entry.evaluation)}});
            }
            json baselines = json::array();
            for (const auto &[key, metrics] : state.baselines.entries())
            {
                baselines.push_back({{"key", key}, {"metrics", rgp::toJson(metrics)}});
            }
            return {{"format", kFormat},
                    {"version", kVersion},
                    {"options", rgp::toJson(options)},
                    {"training_set", rgp::toJson(trainingSet)},
                    {"generation", state.generation},
                    {"random_state", state.randomState},
                    {"population", population},
                    {"history", history},
                    {"hall_of_fame", hallOfFame},
                    {"hall_of_fame_capacity", state.hallOfFame.capacity()},
                    {"fitness_cache", cache},
                    {"baselines", baselines}};
        }

        Checkpoint Checkpoint::fromJson(const json &in)
        {
            if (in.at("format").get<std::string>() != kFormat || in.at("version").get<int>() != kVersion)
            {
                throw std::invalid_argument("not a version-1 gitstar RGP checkpoint");
            }
            Checkpoint checkpoint;
            applyOptionsFromJson(in.at("options"), checkpoint.options);
            checkpoint.trainingSet = trainingSetFromJson(in.at("training_set"));
            TrainerState &state = checkpoint.state;
            state.generation = in.at("generation").get<std::size_t>();
            state.randomState = in.at("random_state").get<std::string>();
            for (const json &individual : in.at("population"))
            {
                state.population.push_back(individualFromJson(individual));
            }
            for (const json &stats : in.at("history"))
            {
                state.history.push_back(generationStatsFromJson(stats));
            }
            state.hallOfFame = HallOfFame(in.at("hall_of_fame_capacity").get<std::size_t>());
            std::vector<HallOfFameEntry> entries;
            for (const json &entry : in.at("hall_of_fame"))
            {
                entries.push_back(hallOfFameEntryFromJson(entry));
            }
            state.hallOfFame.setEntries(std::move(entries));
            for (const json &entry : in.at("fitness_cache"))
            {
                state.cache.insertEntry(
                    parseHexHash(entry.at("hash").get<std::string>()), entry.at("context").get<std::string>(),
                    {entry.at("heuristic").get<std::string>(), evaluationFromJson(entry.at("evaluation"))});
            }
            for (const json &entry : in.at("baselines"))
            {
                state.baselines.insert(entry.at("key").get<std::string>(), metricsFromJson(entry.at("metrics")));
            }
            return checkpoint;
        }

        void Checkpoint::save(const std::string &path) const
        {
            const fs::path target(path);
            if (target.has_parent_path())
            {
                fs::create_directories(target.parent_path());
            }
            const fs::path temporary = target.string() + ".tmp";
            {
                std::ofstream file(temporary, std::ios::trunc);
                file << toJson().dump(1) << '\n';
                if (!file)
                {
                    throw std::runtime_error("cannot write checkpoint '" + temporary.string() + "'");
                }
            }
            fs::rename(temporary, target);
        }

        Checkpoint Checkpoint::load(const std::string &path)
        {
            std::ifstream file(path);
            if (!file)
            {
                throw std::runtime_error("cannot open checkpoint '" + path + "'");
            }
            try
            {
                return fromJson(json::parse(file));
            }
            catch (const std::exception &error)
            {
                throw std::runtime_error("checkpoint '" + path + "': " + error.what());
            }
        }

        std::string checkpointFileName(std::size_t generation)
        {
            char name[40];
            std::snprintf(name, sizeof(name), "generation_%03zu.json", generation);
            return name;
        }

        std::string latestCheckpoint(const std::string &directory)
        {
            const fs::path given(directory);
            if (fs::is_regular_file(given))
            {
                return given.string();
            }
            for (const fs::path &folder : {given / "checkpoints", given})
            {
                if (!fs::is_directory(folder))
                {
                    continue;
                }
                std::string newest;
                for (const fs::directory_entry &entry : fs::directory_iterator(folder))
                {
                    const std::string name = entry.path().filename().string();
                    // Zero-padded generation numbers sort in generation order.
                    if (name.rfind("generation_", 0u) == 0u && entry.path().extension() == ".json" &&
                        entry.path().filename().string() > fs::path(newest).filename().string())
                    {
                        newest = entry.path().string();
                    }
                }
                if (!newest.empty())
                {
                    return newest;
                }
            }
            throw std::runtime_error("no checkpoint (checkpoints/generation_*.json) under '" + directory + "'");
        }
    }  // namespace rgp
}  // namespace gitstar
