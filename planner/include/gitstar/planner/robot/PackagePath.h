#pragma once

#include <string>
#include <vector>

namespace gitstar
{
    namespace robot
    {
        /** True if name is a ROS package URI, "package://<package>/<path>". */
        bool isPackageUri(const std::string &name);

        /** The file a "package://<package>/<path>" URI names. searchPath is tried in order, like
            ROS_PACKAGE_PATH; a directory D holds the package if D itself is it (D/package.xml says
            <name>package</name>, or D has no package.xml and its last component is the package name), or else
            if D/<package> is a directory. The first directory that holds the package decides; the path inside
            must stay inside the package (no ".." escaping it, not absolute). Throws std::invalid_argument naming
            the URI and every directory searched when the package is not found or the URI is malformed. The
            file itself is not checked: loading it reports a missing file. */
        std::string resolvePackageUri(const std::string &uri, const std::vector<std::string> &searchPath);

        /** Splits a colon-separated list of directories (the ROS_PACKAGE_PATH syntax); empty entries are
            dropped. */
        std::vector<std::string> splitPackagePath(const std::string &colonSeparated);

        /** The package search path a tool takes from its environment: GITSTAR_PACKAGE_PATH, then
            ROS_PACKAGE_PATH. Only programs' entry points call this (gitstar-bench); the library itself never
            reads the environment and takes search paths as parameters. */
        std::vector<std::string> packagePathFromEnvironment();
    }  // namespace robot
}  // namespace gitstar
