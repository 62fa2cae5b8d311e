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
        };

        ParsedName parse(const std::string &name)
        {
            const std::size_t colon = name.find(':');
            if (colon == std::string::npos)
            {
                return {name, "", false};
            }
            return {name.substr(0u, colon), name.substr(colon + 1u), true};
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
        return resolve(parsed, name).allocate(si, parsed.heuristic);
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
