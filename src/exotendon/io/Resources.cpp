#include "exotendon/io/Resources.h"

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "exotendon/core/Errors.h"

namespace exotendon {

std::string findResource(const std::string& relative, const std::string& argv0) {
    namespace fs = std::filesystem;
    std::vector<fs::path> roots;
    if (const char* home = std::getenv("EXOTENDON_HOME")) roots.emplace_back(home);
    std::error_code ec;
    const fs::path exe = fs::canonical("/proc/self/exe", ec);
    if (!ec)
        roots.push_back(exe.parent_path().parent_path() / "share" / "exotendon");
    else if (!argv0.empty())
        roots.push_back(fs::path(argv0).parent_path().parent_path() / "share" / "exotendon");
#ifdef EXOTENDON_SOURCE_DIR
    roots.emplace_back(EXOTENDON_SOURCE_DIR);
#endif
    std::string searched;
    for (const fs::path& root : roots) {
        const fs::path candidate = root / relative;
        if (fs::exists(candidate, ec)) return candidate.string();
        searched += (searched.empty() ? "" : ", ") + candidate.string();
    }
    throw InputError("cannot find " + relative + " (searched: " + searched +
                     "); set EXOTENDON_HOME to the folder that holds models/ and data/");
}

}  // namespace exotendon
