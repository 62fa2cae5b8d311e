// The address rule behind "plaintext only on loopback", the token file and the token comparison.
#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>

#include "gitstar/server/TokenAuth.h"
#include "gitstar/server/TransportSecurity.h"

using namespace gitstar::server;

TEST(TransportSecurity, LoopbackAddresses)
{
    for (const char *address :
         {"127.0.0.1:50051", "127.1.2.3:0", "localhost:50051", "[::1]:50051", "[::ffff:127.0.0.1]:1",
          "unix:/tmp/gitstar.sock", "unix-abstract:gitstar", "ipv4:127.0.0.1:5"})
    {
        EXPECT_TRUE(isLoopbackAddress(address)) << address;
    }
    for (const char *address : {"0.0.0.0:50051", "[::]:50051", ":50051", "10.0.0.7:50051", "128.0.0.1:1",
                                "[2001:db8::1]:50051", "planner.example.com:50051", "localhost.evil.com:1"})
    {
        EXPECT_FALSE(isLoopbackAddress(address)) << address;
    }
}

TEST(TransportSecurity, TokenFileIsTrimmedAndMustNotBeEmpty)
{
    const std::string path = "/tmp/gitstar-token-unit-" + std::to_string(::getpid());
    std::ofstream(path) << "s3cret \n\n";
    EXPECT_EQ(readBearerToken(path), "s3cret");
    std::ofstream(path) << " \n";
    EXPECT_THROW(readBearerToken(path), TransportSecurityError);
    std::ofstream(path) << "one\ntwo\n";
    EXPECT_THROW(readBearerToken(path), TransportSecurityError);
    std::remove(path.c_str());
    EXPECT_THROW(readBearerToken(path), TransportSecurityError);
}

TEST(TransportSecurity, ConstantTimeEquals)
{
    EXPECT_TRUE(constantTimeEquals("abc", "abc"));
    EXPECT_FALSE(constantTimeEquals("abc", "abd"));
    EXPECT_FALSE(constantTimeEquals("abc", "ab"));
    EXPECT_FALSE(constantTimeEquals("", "a"));
}

TEST(TransportSecurity, PlaintextOnRoutableAddressNeedsInsecure)
{
    TransportSecurityOptions options;
    EXPECT_THROW(makeServerTransport(options, "0.0.0.0:50051"), TransportSecurityError);
    EXPECT_EQ(makeServerTransport(options, "127.0.0.1:50051").mode, "plaintext");
    options.insecure = true;
    const auto transport = makeServerTransport(options, "0.0.0.0:50051");
    EXPECT_EQ(transport.mode, "plaintext");
    EXPECT_EQ(transport.warnings.size(), 1u);
}
