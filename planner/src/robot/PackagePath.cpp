#include "gitstar/planner/robot/PackagePath.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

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

            /** The root of the package inside one search-path entry, or an empty path. */
            std::filesystem::path packageRoot(const std::filesystem::path &entry, const std::string &package)
            {
                if (!isDirectory(entry))
                {
                    return {};
                }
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

            std::string listed(const std::vector<std::string> &directories)
            {
                if (directories.empty())
                {
                    return "the package search path is empty";
                }
                std::string text = "searched ";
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

        std::string resolvePackageUri(const std::string &uri, const std::vector<std::string> &searchPath)
        {
            if (!isPackageUri(uri))
            {
                throw std::invalid_argument("mesh '" + uri + "': not a package:// URI");
            }
            const std::string rest = uri.substr(kPackageScheme.size());
            const auto slash = rest.find('/');
            const std::string package = rest.substr(0, slash);
            const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
            if (package.empty() || package == "." || package == ".." || inside.empty())
            {
                throw std::invalid_argument("mesh '" + uri + "': expected package://<package>/<path>");
            }
            const std::filesystem::path relative = std::filesystem::path(inside).lexically_normal();
            if (relative.is_absolute() || relative.has_root_name() || relative.empty() || *relative.begin() == "..")
            {
                throw std::invalid_argument("mesh '" + uri + "': the path must stay inside package '" + package + "'");
            }
            for (const std::string &entry : searchPath)
            {
                if (entry.empty())
                {
                    continue;
                }
                const std::filesystem::path root = packageRoot(entry, package);
                if (!root.empty())
                {
                    return (root / relative).string();
                }
            }
            throw std::invalid_argument("mesh '" + uri + "': package '" + package + "' not found (" +
                                        listed(searchPath) +
                                        "; set package_path in the scene file's robot, GITSTAR_PACKAGE_PATH or "
                                        "ROS_PACKAGE_PATH)");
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
