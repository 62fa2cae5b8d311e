// The Python example client (Debian python3-grpcio, stubs generated at build time) plans against the server.
#include <gtest/gtest.h>

#include "service_test_support.h"

using namespace gitstar;
using namespace gitstar::servicetest;

TEST(ServicePythonClient, PlansOnDividingWalls)
{
    const std::string pythonDir = std::string(GITSTAR_BINARY_DIR) + "/python";
    if (access("/usr/bin/python3", X_OK) != 0 || access((pythonDir + "/gitstar_client.py").c_str(), R_OK) != 0)
    {
        GTEST_SKIP() << "no /usr/bin/python3 or no generated Python client in " << pythonDir;
    }
    ServerProcess server({"--workers", "1"});
    ASSERT_TRUE(server.started());
    const std::string command = "PYTHONPATH=" + pythonDir + " timeout 60 /usr/bin/python3 " + pythonDir +
                                "/gitstar_client.py --server " + server.address() +
                                " --problem dividing_walls --dim 4 --time 0.5 --json; echo exit=$?";
    const std::string output = runCommand(command);
    EXPECT_NE(output.find("\"kind\": \"IMPROVED\""), std::string::npos) << output;
    EXPECT_NE(output.find("\"kind\": \"FINAL\""), std::string::npos) << output;
    EXPECT_NE(output.find("\"code\": \"SUCCESS\""), std::string::npos) << output;
    EXPECT_NE(output.find("exit=0"), std::string::npos) << output;
}
