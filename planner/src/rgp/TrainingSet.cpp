#include "gitstar/planner/rgp/TrainingSet.h"

#include <cctype>
#include <stdexcept>

#include "gitstar/planner/problems/PaperBudget.h"

namespace gitstar
{
    namespace rgp
    {
        namespace
        {
            std::vector<std::string> split(const std::string &text, char separator)
            {
                std::vector<std::string> parts;
                std::string current;
                for (const char c : text)
                {
                    if (c == separator)
                    {
                        parts.push_back(current);
                        current.clear();
                    }
                    else if (std::isspace(static_cast<unsigned char>(c)) == 0)
                    {
                        current += c;
                    }
                }
                parts.push_back(current);
                return parts;
            }

            unsigned int parseUnsigned(const std::string &text, const std::string &label)
            {
                if (text.empty() || text.size() > 6u)
                {
                    throw std::invalid_argument("problem '" + label + "': expected a number, got '" + text + "'");
                }
                unsigned int value = 0u;
                for (const char c : text)
                {
                    if (std::isdigit(static_cast<unsigned char>(c)) == 0)
                    {
                        throw std::invalid_argument("problem '" + label + "': expected a number, got '" + text + "'");
                    }
                    value = value * 10u + static_cast<unsigned int>(c - '0');
                }
                return value;
            }
        }  // namespace

        double paperBudgetFor(const std::string &family, unsigned int dimension)
        {
            if (family == "dividing_walls")
            {
                return problems::paperBudget(dimension, 0.3, 0.6);
            }
            if (family == "random_rectangles")
            {
                return problems::paperBudget(dimension, 0.2, 1.5);
            }
            if (family == "goal_enclosure")
            {
                return problems::paperBudget(dimension, 0.1, 0.5);
            }
            throw std::invalid_argument("no paper budget for problem family '" + family + "'");
        }

        ProblemEntry problemFromLabel(const std::string &label, double budgetScale)
        {
            const std::size_t at = label.find('@');
            const std::string name = label.substr(0u, at);
            const std::size_t dash = name.find("-R");
            if (dash == std::string::npos)
            {
                throw std::invalid_argument("problem '" + label + "': expected DW-R<n>, GE-R<n> or RR-R<n>#<k>");
            }
            const std::string family = name.substr(0u, dash);
            const std::size_t hash = name.find('#');
            ProblemEntry entry;
            entry.spec.dimension = parseUnsigned(name.substr(dash + 2u, hash - (dash + 2u)), label);
            if (entry.spec.dimension < 2u)
            {
                throw std::invalid_argument("problem '" + label + "': dimension must be at least 2");
            }
            if (family == "DW" || family == "GE")
            {
                if (hash != std::string::npos)
                {
                    throw std::invalid_argument("problem '" + label + "': only RR problems have instances");
                }
                entry.spec.name = family == "DW" ? "dividing_walls" : "goal_enclosure";
            }
            else if (family == "RR")
            {
                if (hash == std::string::npos)
                {
                    throw std::invalid_argument("problem '" + label + "': RR needs an instance, e.g. RR-R4#1");
                }
                entry.spec.name = "random_rectangles";
                entry.spec.instance = parseUnsigned(name.substr(hash + 1u), label);
                if (entry.spec.instance == 0u)
                {
                    throw std::invalid_argument("problem '" + label + "': instances count from 1");
                }
            }
            else
            {
                throw std::invalid_argument("problem '" + label + "': unknown family '" + family +
                                            "', expected DW, RR or GE");
            }
            double budget = paperBudgetFor(entry.spec.name, entry.spec.dimension);
            if (at != std::string::npos)
            {
                try
                {
                    std::size_t used = 0u;
                    budget = std::stod(label.substr(at + 1u), &used);
                    if (used != label.size() - at - 1u)
                    {
                        throw std::invalid_argument("trailing text");
                    }
                }
                catch (const std::exception &)
                {
                    throw std::invalid_argument("problem '" + label + "': bad budget after '@'");
                }
            }
            entry.budget = budget * budgetScale;
            if (!(entry.budget > 0.0))
            {
                throw std::invalid_argument("problem '" + label + "': the budget must be positive");
            }
            entry.label = name;
            return entry;
        }

        std::vector<ProblemEntry> TrainingSet::trainingProblems() const
        {
            std::vector<ProblemEntry> all;
            for (const Segment &segment : segments)
            {
                all.insert(all.end(), segment.problems.begin(), segment.problems.end());
            }
            return all;
        }

        std::vector<Segment> TrainingSet::parseSegments(const std::string &text, double budgetScale)
        {
            std::vector<Segment> segments;
            for (const std::string &part : split(text, ';'))
            {
                Segment segment;
                for (const std::string &label : split(part, ','))
                {
                    if (!label.empty())
                    {
                        segment.problems.push_back(problemFromLabel(label, budgetScale));
                    }
                }
                if (segment.problems.empty())
                {
                    throw std::invalid_argument("problem set '" + text + "': empty segment");
                }
                segment.name = "segment " + std::to_string(segments.size() + 1u);
                segments.push_back(std::move(segment));
            }
            return segments;
        }

        TrainingSet TrainingSet::paperDefault(double budgetScale)
        {
            TrainingSet set;
            set.segments = parseSegments("DW-R4,RR-R4#1,RR-R4#2,GE-R4;DW-R8,RR-R8#1,RR-R8#2,GE-R8", budgetScale);
            set.segments[0].name = "R^4";
            set.segments[1].name = "R^8";
            for (const char *label : {"RR-R4#3", "RR-R8#3", "DW-R16", "RR-R16#1", "GE-R16"})
            {
                set.validation.push_back(problemFromLabel(label, budgetScale));
            }
            return set;
        }
    }  // namespace rgp
}  // namespace gitstar
