#pragma once
/// @file
/// An output folder that appears whole or not at all. Files are written into a temporary
/// sibling `<target>.tmp-<pid>-<n>`; commit() swaps it in place of `<target>` (an existing
/// target is moved to `<target>.old-<pid>-<n>` first and removed after the swap; if the swap
/// fails, the old one is put back). Without commit() (e.g. an exception unwinds), the
/// destructor removes the temporary folder, so a failed run leaves the old result untouched.
/// Sibling folders sit on the same file system, so the renames are atomic.

#include <filesystem>
#include <string>

#include "exotendon/core/Errors.h"

namespace exotendon {

class AtomicDirectory {
  public:
    /// Creates the parent folders of `target` as needed and the temporary folder. Throws
    /// InputError naming the folder if it cannot be created, or if `target` exists and is not
    /// a folder.
    explicit AtomicDirectory(const std::filesystem::path& target);
    /// Removes the temporary folder unless committed (never throws).
    ~AtomicDirectory();
    AtomicDirectory(const AtomicDirectory&) = delete;
    AtomicDirectory& operator=(const AtomicDirectory&) = delete;

    /// the temporary folder to write files into (absolute)
    const std::filesystem::path& path() const { return temp_; }
    /// path() / `fileName`, as a string for the writers
    std::string file(const std::string& fileName) const { return (temp_ / fileName).string(); }
    /// the final folder (absolute)
    const std::filesystem::path& target() const { return target_; }
    bool committed() const { return committed_; }
    /// problems that did not stop the commit (an old folder that could not be removed)
    const Warnings& warnings() const { return warnings_; }

    /// Replaces the target by the temporary folder. Throws InputError if a rename fails (the
    /// old target is then restored), std::logic_error if called twice.
    void commit();

  private:
    std::filesystem::path target_;
    std::filesystem::path temp_;
    bool committed_ = false;
    Warnings warnings_;
};

}  // namespace exotendon
