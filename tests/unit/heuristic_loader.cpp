// Loading heuristics by built-in name or from a file, and the shipped .heuristic files.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "gitstar/planner/heuristic/Builtins.h"
#include "gitstar/planner/heuristic/HeuristicLoader.h"
#include "gitstar/planner/heuristic/Parser.h"

using namespace gitstar::heuristic;

namespace
{
    /** A file that exists for the lifetime of the object. */
    class TemporaryFile
    {
    public:
        TemporaryFile(const std::string &name, const std::string &contents)
            : path_(testing::TempDir() + "gitstar_heuristic_loader_" + name)
        {
            std::ofstream(path_) << contents;
        }

        ~TemporaryFile() { std::remove(path_.c_str()); }

        const std::string &path() const { return path_; }

    private:
        std::string path_;
    };

    std::string messageOf(const std::string &nameOrPath)
    {
        try
        {
            loadHeuristic(nameOrPath);
        }
        catch (const std::invalid_argument &error)
        {
            return error.what();
        }
        return "(no error)";
    }
}  // namespace

TEST(HeuristicLoader, BuiltinNamesComeFirst)
{
    EXPECT_EQ(builtinHeuristicNames(), (std::vector<std::string>{"eit", "paper"}));
    EXPECT_EQ(loadHeuristic("eit"), parseHeuristic("(h_s + c_st + g_t, h_s + c_st, e_s + e_st + dbar_t)"));
    EXPECT_EQ(loadHeuristic("paper"), builtinHeuristic("paper"));
    EXPECT_FALSE(builtinHeuristicText("EIT").has_value());
    EXPECT_THROW(builtinHeuristic("nope"), std::invalid_argument);
}

TEST(HeuristicLoader, FileWithComments)
{
    const TemporaryFile file("comments.heuristic", "# trained 2026-12-12\n# two keys\n(g_t + h_s,\n  e_s)\n");
    EXPECT_EQ(loadHeuristic(file.path()).toString(), "(g_t + h_s, e_s)");
}

TEST(HeuristicLoader, UnknownNameSaysWhatWasTried)
{
    EXPECT_EQ(messageOf("foo"), "unknown heuristic 'foo': not a built-in (eit, paper) and no such file");
    EXPECT_EQ(messageOf(testing::TempDir()),
              "unknown heuristic '" + testing::TempDir() + "': not a built-in (eit, paper) and no such file");
}

TEST(HeuristicLoader, ParseErrorInFileNamesFileLineAndColumn)
{
    const TemporaryFile file("broken.heuristic", "# header\n(g_t,\n  bar)\n");
    EXPECT_EQ(messageOf(file.path()),
              "heuristic file '" + file.path() +
                  "': parse error at line 3, column 3: expected a terminal (g_s, g_t, h_s, h_t, c_st, e_s, e_st, "
                  "dbar_t, U_s, U_t, w_t, D, N), pi, e or a number, got unknown identifier 'bar'");
    const TemporaryFile empty("empty.heuristic", "");
    EXPECT_EQ(messageOf(empty.path()), "heuristic file '" + empty.path() +
                                           "': parse error at column 1: expected an expression, got end of input");
}

TEST(HeuristicLoader, ShippedFilesMatchTheBuiltins)
{
    for (const std::string &name : builtinHeuristicNames())
    {
        const std::string path = std::string(GITSTAR_SOURCE_DIR) + "/planner/heuristics/" + name + ".heuristic";
        EXPECT_EQ(loadHeuristic(path), builtinHeuristic(name)) << path;
    }
}

TEST(HeuristicLoader, EveryShippedHeuristicFileLoads)
{
    // Trained winners are committed as files next to the built-ins; a file GIT* cannot load is a broken release.
    std::size_t files = 0u;
    for (const auto &entry :
         std::filesystem::directory_iterator(std::string(GITSTAR_SOURCE_DIR) + "/planner/heuristics"))
    {
        if (entry.path().extension() == ".heuristic")
        {
            ++files;
            EXPECT_NO_THROW(loadHeuristic(entry.path().string())) << entry.path();
        }
    }
    EXPECT_GE(files, builtinHeuristicNames().size() + 1u);
}
