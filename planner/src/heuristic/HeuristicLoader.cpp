#include "gitstar/planner/heuristic/HeuristicLoader.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "gitstar/planner/heuristic/Builtins.h"
#include "gitstar/planner/heuristic/Parser.h"

namespace gitstar
{
    namespace heuristic
    {
        namespace
        {
            std::string builtinList()
            {
                std::string names;
                for (const std::string &name : builtinHeuristicNames())
                {
                    names += names.empty() ? "" : ", ";
                    names += name;
                }
                return names;
            }

            bool isRegularFile(const std::string &path)
            {
                std::error_code error;  // Unreadable paths count as missing rather than throwing.
                return std::filesystem::is_regular_file(path, error);
            }
        }  // namespace

        Heuristic loadHeuristic(const std::string &nameOrPath)
        {
            if (builtinHeuristicText(nameOrPath))
            {
                return builtinHeuristic(nameOrPath);
            }
            if (!isRegularFile(nameOrPath))
            {
                throw std::invalid_argument("unknown heuristic '" + nameOrPath + "': not a built-in (" + builtinList() +
                                            ") and no such file");
            }
            std::ifstream file(nameOrPath, std::ios::binary);
            std::ostringstream text;
            text << file.rdbuf();
            if (!file)
            {
                throw std::invalid_argument("heuristic file '" + nameOrPath + "': cannot be read");
            }
            try
            {
                return parseHeuristic(text.str());
            }
            catch (const HeuristicParseError &error)
            {
                throw std::invalid_argument("heuristic file '" + nameOrPath + "': " + error.what());
            }
        }
    }  // namespace heuristic
}  // namespace gitstar
