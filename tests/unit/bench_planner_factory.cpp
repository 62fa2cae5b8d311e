// PlannerFactory: names, suffix rules and messages.

#include <algorithm>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "gitstar/planner/bench/PlannerFactory.h"
#include "gitstar/planner/problems/Problem.h"

namespace
{
    std::string messageOf(const std::string &name)
    {
        try
        {
            gitstar::PlannerFactory::validate(name);
        }
        catch (const std::invalid_argument &error)
        {
            return error.what();
        }
        return "";
    }
}  // namespace

TEST(BenchPlannerFactory, CreatesEveryOmplPlannerByName)
{
    const auto problem = gitstar::problems::makeProblem({});
    const auto setup = problem->makeSetup();
    for (const std::string name : {"rrtconnect", "rrtstar", "informedrrtstar", "bitstar", "abitstar", "aitstar"})
    {
        EXPECT_TRUE(gitstar::PlannerFactory::isKnown(name)) << name;
        const auto planner = gitstar::PlannerFactory::create(name, setup->getSpaceInformation());
        ASSERT_TRUE(planner) << name;
        EXPECT_EQ(planner->getSpaceInformation(), setup->getSpaceInformation());
    }
    const auto names = gitstar::PlannerFactory::names();
    EXPECT_NE(std::find(names.begin(), names.end(), "aitstar"), names.end());
    for (const std::string &name : names)
    {
        EXPECT_EQ(name.find(':'), std::string::npos);
        EXPECT_TRUE(gitstar::PlannerFactory::isKnown(name));
    }
}

TEST(BenchPlannerFactory, RejectsUnknownNamesAndSuffixesOnOmplPlanners)
{
    EXPECT_FALSE(gitstar::PlannerFactory::isKnown("prmstar"));
    EXPECT_EQ(messageOf("prmstar").rfind("unknown planner 'prmstar'; expected one of ", 0), 0u) << messageOf("prmstar");
    EXPECT_NE(messageOf("prmstar").find("rrtconnect"), std::string::npos);
    EXPECT_FALSE(gitstar::PlannerFactory::isKnown("bitstar:paper"));
    EXPECT_NE(messageOf("bitstar:paper").find("'bitstar'"), std::string::npos) << messageOf("bitstar:paper");
    EXPECT_THROW(gitstar::PlannerFactory::create("aitstar:x", nullptr), std::invalid_argument);
    EXPECT_FALSE(gitstar::PlannerFactory::isKnown(""));
}
