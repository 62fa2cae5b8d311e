#include "gitstar/planner/bench/PlannerFactory.h"

#include <functional>
#include <stdexcept>

#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "gitstar/planner/EITstar.h"
#include "gitstar/planner/GITstar.h"

namespace gitstar
{
    namespace
    {
        namespace og = ompl::geometric;

        /** Makes a planner; heuristic is the text after ':' in the name, empty if there is none. */
        using Allocator = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &si,
                                                               const std::string &heuristic)>;

        struct Entry
        {
            const char *name;
            bool acceptsHeuristic;
            Allocator allocate;
            /** For planners with heuristics: throws std::invalid_argument naming an unknown heuristic, so that
                isKnown() can answer without building a planner. Empty: every heuristic is accepted. */
            std::function<void(const std::string &heuristic)> checkHeuristic{};
        };

        /** An OMPL planner, which takes no heuristic. */
        template <typename PlannerT>
        Entry omplEntry(const char *name)
        {
            return {name, false, [](const ompl::base::SpaceInformationPtr &si, const std::string &) {
                        return std::make_shared<PlannerT>(si);
                    }};
        }

        /** An OMPL planner constructed with the given OMPL name. */
        template <typename PlannerT>
        Entry namedOmplEntry(const char *name, const char *omplName)
        {
            return {name, false, [omplName](const ompl::base::SpaceInformationPtr &si, const std::string &) {
                        return std::make_shared<PlannerT>(si, omplName);
                    }};
        }

        /** GIT* with the heuristic named after ':' (a built-in, a file or text), or its default heuristic. */
        Entry gitstarEntry()
        {
            return {"gitstar", true,
                    [](const ompl::base::SpaceInformationPtr &si, const std::string &heuristic) {
                        return heuristic.empty() ? std::make_shared<GITstar>(si)
                                                 : std::make_shared<GITstar>(si, heuristic);
                    },
                    [](const std::string &heuristic) { GITstar::resolveHeuristic(heuristic); }};
        }

        /** Every planner we know, in the order names() lists them. Adding a planner is adding one entry. */
        const std::vector<Entry> &registry()
        {
            static const std::vector<Entry> entries{
                gitstarEntry(),
                omplEntry<EITstar>("eitstar"),
                omplEntry<og::RRTConnect>("rrtconnect"),
                omplEntry<og::RRTstar>("rrtstar"),
                omplEntry<og::InformedRRTstar>("informedrrtstar"),
                // BIT* and ABIT* default to k-nearest neighbours and warn unless their name says so.
                namedOmplEntry<og::BITstar>("bitstar", "kBITstar"),
                namedOmplEntry<og::ABITstar>("abitstar", "kABITstar"),
                omplEntry<og::AITstar>("aitstar"),
            };
            return entries;
        }

        struct ParsedName
        {
            std::string planner;
            std::string heuristic;
            bool hasSuffix;
            /** name=value pairs after '@', applied through the planner's declared parameters. */
            std::vector<std::pair<std::string, std::string>> parameters;
        };

        ParsedName parse(const std::string &fullName)
        {
            // '@' cannot occur in heuristic text, so parameters are split off first.
            std::vector<std::pair<std::string, std::string>> parameters;
            const std::size_t at = fullName.find('@');
            const std::string name = fullName.substr(0u, at);
            for (std::size_t begin = at; begin != std::string::npos;)
            {
                const std::size_t end = fullName.find('@', begin + 1u);
                const std::string assignment =
                    fullName.substr(begin + 1u, end == std::string::npos ? end : end - begin - 1u);
                const std::size_t equals = assignment.find('=');
                if (equals == std::string::npos || equals == 0u)
                {
                    throw std::invalid_argument("planner '" + name + "': parameter '" + assignment +
                                                "' must be name=value");
                }
                parameters.emplace_back(assignment.substr(0u, equals), assignment.substr(equals + 1u));
                begin = end;
            }
            const std::size_t colon = name.find(':');
            if (colon == std::string::npos)
            {
                return {name, "", false, parameters};
            }
            return {name.substr(0u, colon), name.substr(colon + 1u), true, parameters};
        }

        const Entry *find(const std::string &planner)
        {
            for (const Entry &entry : registry())
            {
                if (planner == entry.name)
                {
                    return &entry;
                }
            }
            return nullptr;
        }

        std::string knownNames()
        {
            std::string text;
            for (const Entry &entry : registry())
            {
                text += (text.empty() ? "" : ", ") + std::string(entry.name);
            }
            return text;
        }

        /** The entry for name, or an exception saying what is wrong with it. */
        const Entry &resolve(const ParsedName &parsed, const std::string &name)
        {
            const Entry *entry = find(parsed.planner);
            if (entry == nullptr)
            {
                throw std::invalid_argument("unknown planner '" + parsed.planner + "'; expected one of " +
                                            knownNames());
            }
            if (parsed.hasSuffix && !entry->acceptsHeuristic)
            {
                throw std::invalid_argument("planner '" + parsed.planner + "' takes no heuristic suffix (got '" + name +
                                            "')");
            }
            if (parsed.hasSuffix && parsed.heuristic.empty())
            {
                throw std::invalid_argument("planner '" + parsed.planner + "': empty heuristic after ':' in '" + name +
                                            "'");
            }
            if (parsed.hasSuffix && entry->checkHeuristic)
            {
                entry->checkHeuristic(parsed.heuristic);
            }
            return *entry;
        }
    }  // namespace

    ompl::base::PlannerPtr PlannerFactory::create(const std::string &name, const ompl::base::SpaceInformationPtr &si)
    {
        const ParsedName parsed = parse(name);
        ompl::base::PlannerPtr planner = resolve(parsed, name).allocate(si, parsed.heuristic);
        for (const auto &[parameter, value] : parsed.parameters)
        {
            if (!planner->params().hasParam(parameter))
            {
                throw std::invalid_argument("planner '" + parsed.planner + "' has no parameter '" + parameter + "'");
            }
            // ompl::base::ParamSet reports a bad value only through its return value (and the log).
            if (!planner->params().setParam(parameter, value))
            {
                throw std::invalid_argument("planner '" + parsed.planner + "': bad value '" + value +
                                            "' for parameter '" + parameter + "'");
            }
        }
        return planner;
    }

    void PlannerFactory::validate(const std::string &name)
    {
        resolve(parse(name), name);
    }

    bool PlannerFactory::isKnown(const std::string &name)
    {
        try
        {
            validate(name);
            return true;
        }
        catch (const std::invalid_argument &)
        {
            return false;
        }
    }

    std::vector<std::string> PlannerFactory::names()
    {
        std::vector<std::string> result;
        for (const Entry &entry : registry())
        {
            result.emplace_back(entry.name);
        }
        return result;
    }
}  // namespace gitstar
