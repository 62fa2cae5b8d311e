#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace gitstar
{
    namespace robot
    {
        /** True if name is a ROS package URI, "package://<package>/<path>". */
        bool isPackageUri(const std::string &name);

        /** How far the recursive search below one search-path entry goes, so that an entry like "/" or a home
            directory cannot stall a load. Packages deeper than maxDepth directories below the entry are not
            found; after maxDirectories directories the walk of that entry stops. */
        struct PackageSearchLimits
        {
            std::size_t maxDepth{8};
            std::size_t maxDirectories{10000};
        };

        /** Finds the packages that package:// URIs name on one search path, the way ROS_PACKAGE_PATH and catkin
            do. Each entry D of the search path is tried in order, and the first entry that holds the package
            decides:
            1. D itself is the package: D/package.xml says <name>package</name>, or D has no package.xml and its
               last component is the package name;
            2. D/<package> is a directory;
            3. a package.xml with <name>package</name> below D, searched breadth-first in name order so that the
               shallowest wins. A directory with a package.xml is a package: its subtree is not searched. Hidden
               directories and directories holding CATKIN_IGNORE, COLCON_IGNORE or AMENT_IGNORE are skipped;
               symbolic links are followed, but no directory is entered twice, so link loops end. Bounded by
               PackageSearchLimits.
            The walk of an entry (rule 3) is done at most once per resolver and remembered in it, so one
            resolver serves many URIs of one load. It is not thread-safe; each load owns its own. */
        class PackageResolver
        {
        public:
            /** whereToSetThePath ends the message for a package that is not found, e.g. "set package_path in
                the scene file, GITSTAR_PACKAGE_PATH or ROS_PACKAGE_PATH". */
            explicit PackageResolver(std::vector<std::string> searchPath,
                                     std::string whereToSetThePath =
                                         "set package_path in the scene file's robot, "
                                         "GITSTAR_PACKAGE_PATH or ROS_PACKAGE_PATH",
                                     PackageSearchLimits limits = {});

            /** The file a "package://<package>/<path>" URI names. The path inside must stay inside the package
                (no ".." climbing out of it, not absolute). Throws std::invalid_argument "'<uri>': <reason>"
                when the URI is malformed or the package is not found; the latter names every directory
                searched and any bound the search stopped at. The file itself is not checked: loading it
                reports a missing file. */
            std::string resolve(const std::string &uri);

            const std::vector<std::string> &searchPath() const { return searchPath_; }

        private:
            /** What the walk below one search-path entry found. */
            struct Walk
            {
                std::map<std::string, std::filesystem::path> packages;
                bool depthBoundReached{false};
                bool directoryBoundReached{false};
            };

            const Walk &walk(const std::string &entry);

            std::vector<std::string> searchPath_;
            std::string whereToSetThePath_;
            PackageSearchLimits limits_;
            std::map<std::string, Walk> walks_;
        };

        /** PackageResolver(searchPath).resolve(uri), with messages "mesh '<uri>': <reason>" as URDF meshes
            report them. */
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
