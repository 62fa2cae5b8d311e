#include "gitstar/planner/robot/PackagePath.h"

#include <algorithm>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace gitstar
{
    namespace robot
    {
        namespace
        {
            const std::string kPackageScheme = "package://";

            /** A package.xml larger than this is not a package manifest; refusing it bounds the read. */
            constexpr std::uintmax_t kMaxManifestBytes = 1u << 20;

            std::string trimmed(const std::string &text)
            {
                const auto first = text.find_first_not_of(" \t\r\n");
                if (first == std::string::npos)
                {
                    return "";
                }
                const auto last = text.find_last_not_of(" \t\r\n");
                return text.substr(first, last - first + 1);
            }

            /** The <name> of a package.xml, or "" if there is none or it cannot be read. Comments are dropped
                first, because manifests often carry commented-out template text. */
            std::string manifestName(const std::filesystem::path &manifest)
            {
                std::error_code error;
                if (!std::filesystem::is_regular_file(manifest, error))
                {
                    return "";
                }
                const auto size = std::filesystem::file_size(manifest, error);
                if (error || size > kMaxManifestBytes)
                {
                    return "";
                }
                std::ifstream in(manifest, std::ios::binary);
                std::ostringstream content;
                content << in.rdbuf();
                std::string text = content.str();
                for (auto open = text.find("<!--"); open != std::string::npos; open = text.find("<!--", open))
                {
                    const auto close = text.find("-->", open + 4);
                    text.erase(open, close == std::string::npos ? std::string::npos : close + 3 - open);
                }
                const auto start = text.find("<name>");
                if (start == std::string::npos)
                {
                    return "";
                }
                const auto end = text.find("</name>", start);
                return end == std::string::npos ? "" : trimmed(text.substr(start + 6, end - start - 6));
            }

            bool isDirectory(const std::filesystem::path &path)
            {
                std::error_code error;
                return std::filesystem::is_directory(path, error);
            }

            /** "pkg" for "dir/pkg", "dir/pkg/" and, run from dir/pkg, ".". */
            std::string lastComponent(const std::filesystem::path &directory)
            {
                std::error_code error;
                std::filesystem::path normal = std::filesystem::absolute(directory, error).lexically_normal();
                if (!normal.has_filename())
                {
                    normal = normal.parent_path();
                }
                return normal.filename().string();
            }

            /** The package root by the two direct rules: the entry is the package, or holds <package>/. */
            std::filesystem::path directPackageRoot(const std::filesystem::path &entry, const std::string &package)
            {
                std::error_code error;
                const std::filesystem::path manifest = entry / "package.xml";
                if (std::filesystem::exists(manifest, error))
                {
                    if (manifestName(manifest) == package)
                    {
                        return entry;
                    }
                }
                else if (lastComponent(entry) == package)
                {
                    return entry;
                }
                const std::filesystem::path child = entry / package;
                return isDirectory(child) ? child : std::filesystem::path();
            }

            bool hasManifest(const std::filesystem::path &directory)
            {
                std::error_code error;
                return std::filesystem::exists(directory / "package.xml", error);
            }

            /** catkin, colcon and ament skip directories marked like this; users mark build trees with them. */
            bool markedIgnored(const std::filesystem::path &directory)
            {
                std::error_code error;
                for (const char *marker : {"CATKIN_IGNORE", "COLCON_IGNORE", "AMENT_IGNORE"})
                {
                    if (std::filesystem::exists(directory / marker, error))
                    {
                        return true;
                    }
                }
                return false;
            }

            /** The visible subdirectories of a directory (symbolic links to directories included), sorted by
                name so that the walk and its answer do not depend on the file system's listing order. Listing
                stops after more than atMost, so one huge directory cannot hold the walk up either. */
            std::vector<std::filesystem::path> visibleSubdirectories(const std::filesystem::path &directory,
                                                                     std::size_t atMost)
            {
                std::vector<std::filesystem::path> children;
                std::error_code error;
                std::filesystem::directory_iterator it(directory, error);
                for (; !error && it != std::filesystem::directory_iterator() && children.size() <= atMost;
                     it.increment(error))
                {
                    const std::string name = it->path().filename().string();
                    std::error_code typeError;
                    if (!name.empty() && name[0] != '.' && it->is_directory(typeError))
                    {
                        children.push_back(it->path());
                    }
                }
                std::sort(children.begin(), children.end());
                return children;
            }

            std::string quotedList(const std::vector<std::string> &directories)
            {
                std::string text;
                for (std::size_t i = 0; i < directories.size(); ++i)
                {
                    text += (i == 0 ? "'" : ", '") + directories[i] + "'";
                }
                return text;
            }
        }  // namespace

        bool isPackageUri(const std::string &name)
        {
            return name.compare(0, kPackageScheme.size(), kPackageScheme) == 0;
        }

        PackageResolver::PackageResolver(std::vector<std::string> searchPath, std::string whereToSetThePath,
                                         PackageSearchLimits limits)
            : searchPath_(std::move(searchPath)), whereToSetThePath_(std::move(whereToSetThePath)), limits_(limits)
        {
        }

        const PackageResolver::Walk &PackageResolver::walk(const std::string &entry)
        {
            // Keyed by the real directory, so "ws", "ws/" and "./ws" share one walk.
            const std::filesystem::path start(entry);
            std::error_code error;
            const std::filesystem::path real = std::filesystem::canonical(start, error);
            const std::string key = error ? entry : real.string();
            const auto known = walks_.find(key);
            if (known != walks_.end())
            {
                return known->second;
            }
            Walk &result = walks_[key];
            if (limits_.maxDepth == 0 || hasManifest(start))
            {
                return result;
            }
            std::set<std::filesystem::path> entered{error ? start : real};
            std::deque<std::pair<std::filesystem::path, std::size_t>> pending{{start, 0}};
            std::size_t visited = 0;
            while (!pending.empty())
            {
                const auto [directory, depth] = pending.front();
                pending.pop_front();
                const std::size_t remaining = limits_.maxDirectories - visited;
                const std::vector<std::filesystem::path> children = visibleSubdirectories(directory, remaining);
                if (children.size() > remaining)
                {
                    // Stopping before a directory rather than inside it keeps the answer independent of the
                    // listing order.
                    result.directoryBoundReached = true;
                    return result;
                }
                visited += children.size();
                for (const std::filesystem::path &child : children)
                {
                    std::error_code childError;
                    const std::filesystem::path childReal = std::filesystem::canonical(child, childError);
                    if (childError || !entered.insert(childReal).second)
                    {
                        continue;
                    }
                    if (hasManifest(child))
                    {
                        // emplace keeps the first, i.e. the shallowest, package of a name.
                        const std::string name = manifestName(child / "package.xml");
                        if (!name.empty())
                        {
                            result.packages.emplace(name, child);
                        }
                        continue;
                    }
                    if (markedIgnored(child))
                    {
                        continue;
                    }
                    if (depth + 1 < limits_.maxDepth)
                    {
                        pending.emplace_back(child, depth + 1);
                    }
                    else
                    {
                        result.depthBoundReached = true;
                    }
                }
            }
            return result;
        }

        std::string PackageResolver::resolve(const std::string &uri)
        {
            if (!isPackageUri(uri))
            {
                throw std::invalid_argument("'" + uri + "': not a package:// URI");
            }
            const std::string rest = uri.substr(kPackageScheme.size());
            const auto slash = rest.find('/');
            const std::string package = rest.substr(0, slash);
            const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
            if (package.empty() || package == "." || package == ".." || inside.empty())
            {
                throw std::invalid_argument("'" + uri + "': expected package://<package>/<path>");
            }
            const std::filesystem::path relative = std::filesystem::path(inside).lexically_normal();
            if (relative.is_absolute() || relative.has_root_name() || relative.empty() || *relative.begin() == "..")
            {
                throw std::invalid_argument("'" + uri + "': the path must stay inside package '" + package + "'");
            }
            std::string bounds;
            for (const std::string &entry : searchPath_)
            {
                if (entry.empty() || !isDirectory(entry))
                {
                    continue;
                }
                std::filesystem::path root = directPackageRoot(entry, package);
                if (root.empty())
                {
                    const Walk &below = walk(entry);
                    const auto found = below.packages.find(package);
                    if (found != below.packages.end())
                    {
                        root = found->second;
                    }
                    if (below.directoryBoundReached)
                    {
                        bounds += "; below '" + entry + "' the search stopped after " +
                                  std::to_string(limits_.maxDirectories) + " directories";
                    }
                    if (below.depthBoundReached)
                    {
                        bounds += "; below '" + entry + "' directories deeper than " +
                                  std::to_string(limits_.maxDepth) + " levels were not searched";
                    }
                }
                if (!root.empty())
                {
                    return (root / relative).string();
                }
            }
            const std::string searched =
                searchPath_.empty() ? "the package search path is empty" : "searched " + quotedList(searchPath_);
            throw std::invalid_argument("'" + uri + "': package '" + package + "' not found (" + searched + bounds +
                                        "; " + whereToSetThePath_ + ")");
        }

        std::string resolvePackageUri(const std::string &uri, const std::vector<std::string> &searchPath)
        {
            try
            {
                return PackageResolver(searchPath).resolve(uri);
            }
            catch (const std::invalid_argument &error)
            {
                throw std::invalid_argument(std::string("mesh ") + error.what());
            }
        }

        std::vector<std::string> splitPackagePath(const std::string &colonSeparated)
        {
            std::vector<std::string> directories;
            std::size_t start = 0;
            while (start <= colonSeparated.size())
            {
                const auto colon = colonSeparated.find(':', start);
                const auto end = colon == std::string::npos ? colonSeparated.size() : colon;
                if (end > start)
                {
                    directories.push_back(colonSeparated.substr(start, end - start));
                }
                start = end + 1;
            }
            return directories;
        }

        std::vector<std::string> packagePathFromEnvironment()
        {
            std::vector<std::string> directories;
            for (const char *variable : {"GITSTAR_PACKAGE_PATH", "ROS_PACKAGE_PATH"})
            {
                if (const char *value = std::getenv(variable))
                {
                    for (auto &directory : splitPackagePath(value))
                    {
                        directories.push_back(std::move(directory));
                    }
                }
            }
            return directories;
        }
    }  // namespace robot
}  // namespace gitstar
