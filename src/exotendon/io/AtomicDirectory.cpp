#include "exotendon/io/AtomicDirectory.h"

#include <unistd.h>

#include <atomic>
#include <stdexcept>
#include <system_error>

namespace exotendon {

namespace fs = std::filesystem;

namespace {

/// `<target><tag><pid>-<n>` that does not exist yet, for n = 0, 1, ...
fs::path freshSibling(const fs::path& target, const std::string& tag) {
    static std::atomic<unsigned> counter{0};
    while (true) {
        fs::path candidate = target;
        candidate += tag + std::to_string(::getpid()) + "-" + std::to_string(counter++);
        std::error_code ec;
        if (!fs::exists(candidate, ec) && !ec) return candidate;
    }
}

}  // namespace

AtomicDirectory::AtomicDirectory(const fs::path& target) {
    std::error_code ec;
    target_ = fs::absolute(target, ec).lexically_normal();
    if (ec) throw InputError(target.string(), 0, "", "cannot resolve the folder: " + ec.message());
    if (!target_.has_filename()) target_ = target_.parent_path();  // "out/" -> "out"
    if (target_ == target_.root_path())
        throw InputError(target_.string(), 0, "", "cannot use the root folder as an output folder");
    if (fs::exists(target_, ec) && !fs::is_directory(target_, ec)) {
        throw InputError(target_.string(), 0, "",
                         "exists and is not a folder; refusing to replace it");
    }
    fs::create_directories(target_.parent_path(), ec);
    if (ec) {
        throw InputError(target_.parent_path().string(), 0, "",
                         "cannot create the folder: " + ec.message());
    }
    while (true) {
        temp_ = freshSibling(target_, ".tmp-");
        if (fs::create_directory(temp_, ec)) break;
        if (ec)
            throw InputError(temp_.string(), 0, "", "cannot create the folder: " + ec.message());
    }
}

AtomicDirectory::~AtomicDirectory() {
    if (committed_) return;
    std::error_code ec;
    fs::remove_all(temp_, ec);
}

void AtomicDirectory::commit() {
    if (committed_) throw std::logic_error("AtomicDirectory::commit() called twice");
    std::error_code ec;
    fs::path old;
    if (fs::exists(target_, ec)) {
        old = freshSibling(target_, ".old-");
        fs::rename(target_, old, ec);
        if (ec) {
            throw InputError(
                target_.string(), 0, "",
                "cannot move the old folder aside to " + old.string() + ": " + ec.message());
        }
    }
    fs::rename(temp_, target_, ec);
    if (ec) {
        const std::string why = ec.message();
        std::error_code restore;
        if (!old.empty()) fs::rename(old, target_, restore);
        throw InputError(
            target_.string(), 0, "",
            "cannot move the new result " + temp_.string() + " into place: " + why +
                (old.empty() || !restore ? "" : "; the old folder is at " + old.string()));
    }
    committed_ = true;
    if (!old.empty()) {
        fs::remove_all(old, ec);
        if (ec)
            warnings_.push_back("could not remove the old folder " + old.string() + ": " +
                                ec.message());
    }
}

}  // namespace exotendon
