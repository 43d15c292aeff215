#pragma once
// The contents of a folder by relative path, to compare what runs wrote byte for byte.
#include <filesystem>
#include <map>
#include <string>

#include "RunApp.h"

namespace exotendon::test {

/// What folderContents lists besides the regular files.
enum class Folders {
    Skip,   ///< regular files only
    Listed  ///< every entry: folders as "<name>/" with no content, anything else read as a file
};

/// relative path -> bytes of every regular file below `dir` (with Folders::Listed, of every
/// entry).
inline std::map<std::string, std::string> folderContents(const std::filesystem::path& dir,
                                                         Folders folders = Folders::Skip) {
    std::map<std::string, std::string> files;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
        const std::string name = std::filesystem::relative(e.path(), dir).string();
        if (folders == Folders::Listed && e.is_directory())
            files[name + "/"] = "";
        else if (folders == Folders::Listed || e.is_regular_file())
            files[name] = readText(e.path().string());
    }
    return files;
}

}  // namespace exotendon::test
