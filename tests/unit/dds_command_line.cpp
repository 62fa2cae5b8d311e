// The server's --dds flags and dds-echo's options, as the server and the CLI register them.
// Built only together with the DDS mirror (GITSTAR_BUILD_SERVICE=ON); otherwise this file is empty.
#if __has_include("gitstar/dds/CommandLine.h")
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <string>
#include <vector>

#include "gitstar/dds/CommandLine.h"
#include "gitstar/dds/DdsError.h"
#include "gitstar/dds/LoopbackConfig.h"

using namespace gitstar::dds;

namespace
{
    void parse(CLI::App &app, std::vector<std::string> args)
    {
        // CLI11 takes the arguments in reverse order.
        std::vector<std::string> reversed(args.rbegin(), args.rend());
        app.parse(reversed);
    }
}  // namespace

TEST(DdsCommandLine, DefaultsLeaveDdsOff)
{
    CLI::App app;
    MirrorFlags flags;
    addMirrorFlags(app, flags);
    parse(app, {});
    EXPECT_FALSE(flags.enabled);
    EXPECT_EQ(startMirror(flags), nullptr);
    EXPECT_TRUE(flags.options.publishTrajectories);
    EXPECT_EQ(flags.options.trajectoryTopic, "rt/gitstar/joint_trajectory");
}

TEST(DdsCommandLine, FlagsFillTheMirrorOptions)
{
    CLI::App app;
    MirrorFlags flags;
    addMirrorFlags(app, flags);
    parse(app, {"--dds", "--dds-domain", "42", "--dds-trajectory-topic", "rt/arm_controller/joint_trajectory",
                "--dds-no-trajectory", "--dds-frame-id", "base_link", "--dds-loopback"});
    EXPECT_TRUE(flags.enabled);
    EXPECT_TRUE(flags.loopback);
    EXPECT_EQ(flags.options.domainId, 42u);
    EXPECT_EQ(flags.options.trajectoryTopic, "rt/arm_controller/joint_trajectory");
    EXPECT_FALSE(flags.options.publishTrajectories);
    EXPECT_EQ(flags.options.frameId, "base_link");
}

TEST(DdsCommandLine, DomainOutOfRangeIsAParseError)
{
    CLI::App app;
    MirrorFlags flags;
    addMirrorFlags(app, flags);
    EXPECT_THROW(parse(app, {"--dds", "--dds-domain", "300"}), CLI::ValidationError);
}

TEST(DdsCommandLine, StartMirrorAppliesLoopbackAndStarts)
{
    MirrorFlags flags;
    flags.enabled = true;
    flags.loopback = true;
    flags.options.domainId = static_cast<std::uint32_t>(getpid() % 200) + 10;
    const std::unique_ptr<DdsMirror> mirror = startMirror(flags);
    ASSERT_NE(mirror, nullptr);
    EXPECT_EQ(std::string(std::getenv("CYCLONEDDS_URI")), loopbackConfig());
}

TEST(DdsCommandLine, EchoOptionsParse)
{
    CLI::App app;
    EchoOptions options;
    addEchoOptions(app, options);
    parse(app, {"--topic", "gitstar/plan_status", "--count", "3", "--format", "json", "--timeout", "2.5"});
    EXPECT_EQ(options.topic, "gitstar/plan_status");
    EXPECT_EQ(options.count, 3u);
    EXPECT_TRUE(options.json);
    EXPECT_DOUBLE_EQ(options.timeoutSeconds, 2.5);
    EXPECT_THROW(parse(app, {"--format", "xml"}), CLI::ValidationError);
}

#endif  // __has_include("gitstar/dds/CommandLine.h")
