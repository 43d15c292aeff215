#include "exotendon/io/AtomicDirectory.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <system_error>

#include "exotendon/core/Text.h"
#include "exotendon/io/SignalCleanup.h"

#ifndef EXOTENDON_VERSION
#define EXOTENDON_VERSION "unknown"
#endif

namespace exotendon {

namespace fs = std::filesystem;

namespace {

std::atomic<unsigned>& counter() {
    static std::atomic<unsigned> n{0};
    return n;
}

std::string uniqueTag() { return std::to_string(::getpid()) + "-" + std::to_string(counter()++); }

/// `<target><tag><pid>-<n>` that does not exist yet
fs::path freshSibling(const fs::path& target, const std::string& tag) {
    while (true) {
        fs::path candidate = target;
        candidate += tag + uniqueTag();
        std::error_code ec;
        if (!fs::exists(fs::symlink_status(candidate, ec))) return candidate;
    }
}

constexpr const char* kInsidePrefix = ".exotendon-tmp-";

std::string readFileOrEmpty(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) return "";
    return std::string{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// What an old result's manifest (and its record of additions) says it owns.
struct Owned {
    bool manifest = false;               ///< a manifest file is there
    std::set<std::string> files;         ///< relative paths of the files written
    std::set<std::string> folders;       ///< their ancestor folders
    std::vector<std::string> later;      ///< top-level names added by a later step
    std::set<std::string> added;         ///< files the later step recorded (below `later`)
    std::set<std::string> addedFolders;  ///< their ancestor folders
};

/// A relative path that stays inside its folder: not empty, not absolute, no `..`.
bool isInsidePath(const std::string& rel) {
    if (rel.empty() || rel.front() == '/') return false;
    for (const auto& part : fs::path(rel))
        if (part == ".." || part == ".") return false;
    return true;
}

/// The files `dir`'s record of additions lists below the entries `later` (others ignored).
void readAdditions(const fs::path& dir, Owned& o) {
    const nlohmann::json j =
        nlohmann::json::parse(readFileOrEmpty(dir / AtomicDirectory::kAdditions), nullptr, false);
    if (!j.is_object() || j.value("program", "") != "exotendon" || !j.contains("files") ||
        !j["files"].is_array())
        return;
    for (const auto& f : j["files"]) {
        if (!f.is_string() || !isInsidePath(f.get<std::string>())) continue;
        const std::string rel = fs::path(f.get<std::string>()).lexically_normal().generic_string();
        const std::string top = rel.substr(0, rel.find('/'));
        if (std::find(o.later.begin(), o.later.end(), top) == o.later.end()) continue;
        o.added.insert(rel);
        for (fs::path p = fs::path(rel).parent_path(); !p.empty(); p = p.parent_path())
            o.addedFolders.insert(p.generic_string());
    }
}

Owned parseManifest(const std::string& text, bool present) {
    Owned o;
    o.manifest = present;
    if (!present) return o;
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (!j.is_object()) return o;  // unreadable: only the manifest itself is owned
    if (j.contains("files") && j["files"].is_array())
        for (const auto& f : j["files"])
            if (f.is_string()) o.files.insert(f.get<std::string>());
    if (j.contains("added_later") && j["added_later"].is_array())
        for (const auto& f : j["added_later"])
            if (f.is_string() && !f.get<std::string>().empty())
                o.later.push_back(f.get<std::string>());
    for (const std::string& f : o.files)
        for (fs::path p = fs::path(f).parent_path(); !p.empty(); p = p.parent_path())
            o.folders.insert(p.generic_string());
    return o;
}

/// What the result in `dir` owns: its manifest's files, and those its record of additions lists.
Owned parseManifestIn(const fs::path& dir, const std::string& text, bool present) {
    Owned o = parseManifest(text, present);
    if (o.manifest) readAdditions(dir, o);
    return o;
}

/// A result written before manifests existed: summary.json or calibration.json says exotendon
/// wrote it; then its known output names are owned (and nothing else).
Owned legacyResult(const fs::path& dir) {
    Owned o;
    bool ours = false;
    for (const char* name : {"summary.json", "calibration.json"}) {
        const nlohmann::json j = nlohmann::json::parse(readFileOrEmpty(dir / name), nullptr, false);
        ours = ours || (j.is_object() && j.contains("program") && j["program"].is_string() &&
                        j["program"].get<std::string>().rfind("exotendon ", 0) == 0);
    }
    if (!ours) return o;
    o.manifest = false;
    for (const char* name : {"summary.csv", "strides.csv", "summary.json", "events.csv",
                             "model.json", "calibration.json", "activation_pattern.csv", "fit.csv"})
        o.files.insert(name);
    o.later = {"figures", "report.html"};
    std::error_code ec;
    for (auto it = fs::directory_iterator(dir / "series", ec); !ec && it != fs::end(it);
         it.increment(ec)) {
        const std::string name = it->path().filename().string();
        const std::string ext = it->path().extension().string();
        if (name.rfind("stride", 0) == 0 && (ext == ".sto" || ext == ".csv") &&
            it->is_regular_file())
            o.files.insert("series/" + name);
    }
    if (fs::is_directory(dir / "series", ec)) o.folders.insert("series");
    readAdditions(dir, o);
    return o;
}

/// A temporary name of a later step's writer, whose content is its own: `.figures.tmp-1`,
/// `figures.tmp-1`, `.figures.old-1`, `.figures.tmp-old-1`, `.report.html.tmp-1`.
bool isLaterTemporary(std::string top, const std::vector<std::string>& later) {
    if (!top.empty() && top.front() == '.') top.erase(0, 1);
    for (const std::string& l : later)
        if (startsWith(top, l + ".tmp-") || startsWith(top, l + ".old-")) return true;
    return false;
}

bool isLaterName(const std::string& top, const std::vector<std::string>& later) {
    return std::find(later.begin(), later.end(), top) != later.end();
}

/// An entry below a later step's names (`figures/...`, `report.html`) is owned only if that
/// step recorded it (or it is a folder of such a file); a later folder itself is owned.
bool isOwnedAddition(const std::string& rel, const std::string& top, bool folder,
                     const Owned& owned) {
    if (rel == top && folder) return true;
    return owned.added.count(rel) > 0 || (folder && owned.addedFolders.count(rel) > 0);
}

/// Appends every entry below `root` as (its path relative to `base`, is a folder not a symlink).
/// Throws InputError naming `root` if it cannot be listed.
void appendEntries(const fs::path& root, const fs::path& base,
                   std::vector<std::pair<std::string, bool>>& entries) {
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::end(it);
         it.increment(ec)) {
        std::error_code e2;
        const bool folder = it->is_directory(e2) && !it->is_symlink(e2);
        entries.emplace_back(fs::relative(it->path(), base).generic_string(), folder);
    }
    if (ec) throw InputError(root.string(), 0, "", "cannot list the folder: " + ec.message());
}

/// The first entry below `dir` (sorted, relative) that `owned` does not cover, or "".
std::string firstForeign(const fs::path& dir, const Owned& owned) {
    std::vector<std::pair<std::string, bool>> entries;  // relative path, is a folder
    appendEntries(dir, dir, entries);
    std::sort(entries.begin(), entries.end());
    for (const auto& [rel, folder] : entries) {
        const std::string top = rel.substr(0, rel.find('/'));
        if (owned.manifest && rel == AtomicDirectory::kManifest) continue;
        if ((owned.manifest || !owned.later.empty()) && rel == AtomicDirectory::kAdditions &&
            !folder)
            continue;
        if (owned.manifest && startsWith(top, kInsidePrefix)) continue;
        if (isLaterTemporary(top, owned.later)) continue;
        if (isLaterName(top, owned.later)) {
            if (isOwnedAddition(rel, top, folder, owned)) continue;
            return rel;
        }
        if (owned.files.count(rel) || owned.folders.count(rel)) continue;
        return rel;
    }
    return "";
}

std::string foreignMessage(const std::string& foreign, bool manifest) {
    return manifest ? "'" + foreign + "' is not one of the files exotendon wrote there (neither " +
                          AtomicDirectory::kManifest + " nor " + AtomicDirectory::kAdditions +
                          " lists it)"
                    : "it is not an exotendon result (no " +
                          std::string(AtomicDirectory::kManifest) + ") and holds '" + foreign + "'";
}

/// A folder at or below `dir` whose entries cannot be removed, or "".
std::string firstUnwritable(const fs::path& dir) {
    if (::access(dir.c_str(), W_OK | X_OK) != 0) return dir.string();
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
         it.increment(ec)) {
        std::error_code e2;
        if (it->is_directory(e2) && !it->is_symlink(e2) &&
            ::access(it->path().c_str(), W_OK | X_OK) != 0)
            return it->path().string();
    }
    return "";
}

bool contains(const fs::path& folder, const fs::path& file) {
    auto f = file.begin();
    for (auto d = folder.begin(); d != folder.end(); ++d, ++f) {
        if (d->empty()) continue;  // a trailing separator
        if (f == file.end() || *d != *f) return false;
    }
    return true;
}

fs::path resolveTarget(const fs::path& raw) {
    std::error_code ec;
    fs::path target = fs::absolute(raw, ec).lexically_normal();
    if (ec) throw InputError(raw.string(), 0, "", "cannot resolve the folder: " + ec.message());
    if (!target.has_filename()) target = target.parent_path();  // "out/" -> "out"
    if (fs::is_symlink(fs::symlink_status(target, ec))) {
        const fs::path link = fs::read_symlink(target, ec);
        const fs::path resolved = fs::canonical(target, ec);
        if (ec)
            throw InputError(target.string(), 0, "",
                             "is a symbolic link to " + link.string() +
                                 ", which does not exist; create that folder or give another "
                                 "output folder");
        target = resolved;
    }
    if (target == target.root_path())
        throw InputError(target.string(), 0, "", "cannot use the root folder as an output folder");
    return target;
}

/// The checks of AtomicDirectory; fills what the commit needs to know.
struct Inspection {
    bool exists = false;
    bool mountPoint = false;
    dev_t device = 0;
    ino_t inode = 0;
    std::string manifestText;
    std::string manifestId;  ///< inode and change time of the manifest ("" if none)
};

/// Identity of a file: a manifest replaced by another run differs even with the same text.
std::string fileId(const fs::path& p) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0) return "";
    return std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino) + ":" +
           std::to_string(st.st_ctim.tv_sec) + "." + std::to_string(st.st_ctim.tv_nsec);
}

Inspection inspect(const fs::path& target, const AtomicDirectory::Spec& spec) {
    Inspection in;
    std::error_code ec;
    const fs::file_status st = fs::status(target, ec);
    in.exists = fs::exists(st);
    if (in.exists && !fs::is_directory(st))
        throw InputError(target.string(), 0, "",
                         "exists and is not a folder; refusing to replace it");
    const fs::path canonicalTarget = fs::weakly_canonical(target, ec);
    for (const std::string& input : spec.inputs) {
        if (input.empty()) continue;
        const fs::path file = fs::weakly_canonical(fs::absolute(input, ec), ec);
        if (!ec && contains(canonicalTarget, file))
            throw InputError(target.string(), 0, "",
                             "the output folder contains the input file " + input +
                                 "; writing the result there could replace it. Give an output "
                                 "folder outside the inputs' folders");
    }
    if (!in.exists) return in;

    const fs::path manifest = target / AtomicDirectory::kManifest;
    const bool present = fs::is_regular_file(manifest, ec);
    in.manifestText = present ? readFileOrEmpty(manifest) : "";
    in.manifestId = fileId(manifest);
    const std::string foreign = firstForeign(
        target, present ? parseManifestIn(target, in.manifestText, true) : legacyResult(target));
    if (!foreign.empty())
        throw InputError(target.string(), 0, "",
                         "refusing to replace this folder: " + foreignMessage(foreign, present) +
                             ". Nothing was changed; give a new or empty output folder, or move "
                             "the file away." +
                             AtomicDirectory::unrecordedAdditionsNote(target, foreign));
    const std::string locked = firstUnwritable(target);
    if (!locked.empty())
        throw InputError(target.string(), 0, "",
                         "cannot replace the old result: " + locked +
                             " is write-protected, so its files could not be removed. Make it "
                             "writable or give another output folder");
    struct stat self {};
    struct stat parent {};
    if (::lstat(target.c_str(), &self) == 0) {
        in.device = self.st_dev;
        in.inode = self.st_ino;
        if (::stat(target.parent_path().c_str(), &parent) == 0)
            in.mountPoint = parent.st_dev != self.st_dev || parent.st_ino == self.st_ino;
    }
    return in;
}

[[noreturn]] void concurrent(const fs::path& target) {
    throw ConcurrentWriteError("another run replaced " + target.string() +
                               " while this one was running; its result is kept and this run's "
                               "was discarded");
}

int renameat2Compat(const fs::path& from, const fs::path& to, unsigned flags) {
#ifdef RENAME_EXCHANGE
    return ::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), flags);
#else
    (void)from, (void)to, (void)flags;
    errno = ENOSYS;
    return -1;
#endif
}

#ifdef RENAME_EXCHANGE
constexpr unsigned kExchange = RENAME_EXCHANGE, kNoReplace = RENAME_NOREPLACE;
#else
constexpr unsigned kExchange = 2, kNoReplace = 1;
#endif

/// rename(from, to), copying where they are on different file systems.
void moveFile(const fs::path& from, const fs::path& to) {
    if (::rename(from.c_str(), to.c_str()) == 0) return;
    const int err = errno;
    if (err != EXDEV)
        throw InputError(to.string(), 0, "",
                         "cannot move the new file into place: " + std::string(std::strerror(err)));
    fs::path temp = to.parent_path() / ("." + to.filename().string() + ".tmp-" + uniqueTag());
    std::error_code ec;
    fs::copy_file(from, temp, fs::copy_options::overwrite_existing, ec);
    if (!ec) fs::rename(temp, to, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(temp, ignored);
        throw InputError(to.string(), 0, "", "cannot write the new file: " + ec.message());
    }
    fs::remove(from, ec);
}

/// Regular files below `dir`, relative, sorted.
std::vector<std::string> filesBelow(const fs::path& dir) {
    std::vector<std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) files.push_back(fs::relative(e.path(), dir).generic_string());
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace

std::string AtomicDirectory::unrecordedAdditionsNote(const fs::path& dir,
                                                     const std::string& foreign) {
    const std::string top = foreign.substr(0, foreign.find('/'));
    std::error_code ec;
    if ((top != "figures" && top != "report.html") || fs::exists(dir / kAdditions, ec)) return "";
    return " If this is a result of an earlier exotendon, which did not record the figures it "
           "wrote, move or delete its figures/ (and report.html) once: they cannot be told from "
           "files of yours";
}

AtomicDirectory::Recorded AtomicDirectory::recorded(const fs::path& dir) {
    Recorded r;
    const nlohmann::json j =
        nlohmann::json::parse(readFileOrEmpty(dir / kManifest), nullptr, false);
    if (!j.is_object() || j.value("program", "") != "exotendon") {
        r.addedLater = {"figures", "report.html"};
        return r;
    }
    r.manifest = true;
    if (j.contains("kind") && j["kind"].is_string()) r.kind = j["kind"].get<std::string>();
    const Owned o = parseManifest(j.dump(), true);
    r.addedLater = o.later;
    return r;
}

std::string AtomicDirectory::firstUnrecordedAddition(const fs::path& dir,
                                                     const std::vector<std::string>& names) {
    Owned owned;
    owned.later = names;
    readAdditions(dir, owned);
    std::vector<std::pair<std::string, bool>> entries;  // relative path, is a folder
    std::error_code ec;
    for (const std::string& name : names) {
        const fs::path top = dir / name;
        const fs::file_status st = fs::symlink_status(top, ec);
        if (!fs::exists(st)) continue;
        entries.emplace_back(name, fs::is_directory(st));
        if (fs::is_directory(st)) appendEntries(top, dir, entries);
    }
    std::sort(entries.begin(), entries.end());
    for (const auto& [rel, folder] : entries)
        if (!isOwnedAddition(rel, rel.substr(0, rel.find('/')), folder, owned)) return rel;
    return "";
}

void AtomicDirectory::recordAdditions(const fs::path& dir, const std::vector<std::string>& names) {
    std::vector<std::string> files;
    std::error_code ec;
    for (const std::string& name : names) {
        const fs::path top = dir / name;
        const fs::file_status st = fs::symlink_status(top, ec);
        if (fs::is_regular_file(st)) files.push_back(name);
        if (!fs::is_directory(st)) continue;
        for (const std::string& rel : filesBelow(top)) files.push_back(name + "/" + rel);
    }
    std::sort(files.begin(), files.end());
    nlohmann::ordered_json j;
    j["format"] = "exotendon-additions-1";
    j["program"] = "exotendon";
    j["version"] = EXOTENDON_VERSION;
    j["note"] =
        "the files a later step of exotendon (its figures) wrote into this folder; a new run "
        "replaces them, and refuses to touch the folder while it holds files not listed here or "
        "in " +
        std::string(kManifest) + ".";
    j["files"] = files;
    const fs::path record = dir / kAdditions;
    const fs::path temp = dir / (std::string(kAdditions) + ".tmp-" + uniqueTag());
    SignalCleanup::add(temp);
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        out << j.dump(2) << '\n';
        out.close();
        if (!out || ::rename(temp.c_str(), record.c_str()) != 0) {
            const std::string why = out ? std::strerror(errno) : "write failed (disk full?)";
            fs::remove(temp, ec);
            SignalCleanup::remove(temp);
            throw InputError(record.string(), 0, "", "cannot record the figures written: " + why);
        }
    }
    SignalCleanup::remove(temp);
}

void AtomicDirectory::removeAdditions(const fs::path& dir, const std::vector<std::string>& names) {
    Owned owned;
    owned.later = names;
    readAdditions(dir, owned);
    std::error_code ec;
    for (const std::string& f : owned.added)
        if (!fs::is_directory(fs::symlink_status(dir / f, ec))) fs::remove(dir / f, ec);
    std::vector<std::string> folders(owned.addedFolders.begin(), owned.addedFolders.end());
    for (const std::string& name : names)
        if (fs::is_directory(fs::symlink_status(dir / name, ec))) folders.push_back(name);
    std::sort(folders.begin(), folders.end(),
              [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
    for (const std::string& d : folders) fs::remove(dir / d, ec);  // if empty
    fs::remove(dir / kAdditions, ec);
}

fs::path AtomicDirectory::check(const fs::path& target, const Spec& spec) {
    const fs::path resolved = resolveTarget(target);
    inspect(resolved, spec);
    return resolved;
}

AtomicDirectory::AtomicDirectory(const fs::path& target, Spec spec) : spec_(std::move(spec)) {
    target_ = resolveTarget(target);
    const Inspection in = inspect(target_, spec_);
    existed_ = in.exists;
    device_ = in.device;
    inode_ = in.inode;
    oldManifest_ = in.manifestText;
    oldManifestId_ = in.manifestId;
    std::error_code ec;
    fs::create_directories(target_.parent_path(), ec);
    if (ec) {
        throw InputError(target_.parent_path().string(), 0, "",
                         "cannot create the folder: " + ec.message());
    }
    auto hold = SignalCleanup::hold();  // the temporary folder is registered as it is made
    inPlace_ = spec_.inPlace || in.mountPoint;
    while (!inPlace_) {
        temp_ = freshSibling(target_, ".tmp-");
        if (::mkdir(temp_.c_str(), 0777) == 0) break;
        const int err = errno;
        if (err == EEXIST) continue;
        if (existed_ && (err == EACCES || err == EPERM || err == EROFS)) {
            inPlace_ = true;  // the parent cannot take a sibling: write into the target
            break;
        }
        throw InputError(temp_.string(), 0, "",
                         "cannot create the folder: " + std::string(std::strerror(err)));
    }
    if (inPlace_) {
        if (!existed_) {
            if (::mkdir(target_.c_str(), 0777) != 0)
                throw InputError(target_.string(), 0, "",
                                 "cannot create the folder: " + std::string(std::strerror(errno)));
            createdTarget_ = true;
        }
        while (true) {
            temp_ = target_ / (kInsidePrefix + uniqueTag());
            if (::mkdir(temp_.c_str(), 0777) == 0) break;
            if (errno == EEXIST) continue;
            const int err = errno;
            if (createdTarget_) fs::remove(target_, ec);
            throw InputError(temp_.string(), 0, "",
                             "cannot create the folder: " + std::string(std::strerror(err)));
        }
    }
    SignalCleanup::add(temp_);
}

AtomicDirectory::AtomicDirectory(const fs::path& target) : AtomicDirectory(target, Spec{}) {}

AtomicDirectory::~AtomicDirectory() {
    if (committed_) return;
    std::error_code ec;
    fs::remove_all(temp_, ec);
    SignalCleanup::remove(temp_);
    if (createdTarget_) fs::remove(target_, ec);  // only if still empty
}

void AtomicDirectory::writeManifest(const fs::path& file) const {
    nlohmann::ordered_json j;
    j["format"] = "exotendon-manifest-1";
    j["program"] = "exotendon";
    j["version"] = EXOTENDON_VERSION;
    j["kind"] = spec_.kind;
    j["command"] = spec_.command;
    j["note"] =
        "exotendon owns this folder: a new run may replace it whole. Files not listed here make "
        "exotendon refuse to replace it.";
    std::vector<std::string> files = filesBelow(temp_);
    files.erase(std::remove(files.begin(), files.end(), std::string(kManifest)), files.end());
    j["files"] = files;
    j["added_later"] = spec_.addedLater;
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << j.dump(2) << '\n';
    out.close();
    if (!out) throw InputError(file.string(), 0, "", "write failed (disk full?)");
}

void AtomicDirectory::commit() {
    // a call out of order by the directory's owner, the program's own code: an internal invariant
    if (committed_) throw std::logic_error("AtomicDirectory::commit() called twice");
    writeManifest(temp_ / kManifest);
    fs::path leftover;
    {
        auto hold = SignalCleanup::hold();  // a signal now waits until the result is in place
        if (inPlace_) {
            commitInPlace();
        } else {
            commitSwap();
        }
        leftover = temp_;  // the old content (swap) or the emptied staging folder (in place)
        if (existed_ && !inPlace_) {
            // A file added to the old result while this run computed (after the check) is not
            // the program's: the old content is then kept whole, beside the new result.
            std::string foreign;
            try {
                std::error_code e;
                const bool present = fs::is_regular_file(leftover / kManifest, e);
                foreign = firstForeign(
                    leftover,
                    present ? parseManifestIn(leftover, readFileOrEmpty(leftover / kManifest), true)
                            : legacyResult(leftover));
            } catch (const InputError& e) {
                foreign = std::string("(") + e.what() + ")";
            }
            if (!foreign.empty()) {
                SignalCleanup::remove(leftover);
                warnings_.push_back("the old result was kept at " + leftover.string() +
                                    ": it holds '" + foreign +
                                    "', which exotendon did not write (added while this run was "
                                    "computing); move what you need out of it, then delete it");
                return;
            }
        }
    }
    // The old content is removed after the swap; a signal meanwhile removes it too.
    std::error_code ec;
    const bool there = fs::exists(fs::symlink_status(leftover, ec));
    ec.clear();
    if (there) fs::remove_all(leftover, ec);
    if (ec)
        warnings_.push_back("could not remove the old result " + leftover.string() + ": " +
                            ec.message());
    SignalCleanup::remove(leftover);
}

void AtomicDirectory::commitSwap() {
    struct stat now {};
    const bool existsNow = ::lstat(target_.c_str(), &now) == 0;
    if (!existed_) {
        if (existsNow) concurrent(target_);
        int err = 0;
        if (renameat2Compat(temp_, target_, kNoReplace) == 0) {
            committed_ = true;
            return;
        }
        err = errno;
        if (err == EINVAL || err == ENOSYS) {  // no renameat2 here: plain rename
            if (::rename(temp_.c_str(), target_.c_str()) == 0) {
                committed_ = true;
                return;
            }
            err = errno;
        }
        if (err == EEXIST || err == ENOTEMPTY) concurrent(target_);
        throw InputError(
            target_.string(), 0, "",
            "cannot move the new result " + temp_.string() + " into place: " + std::strerror(err));
    }
    if (!existsNow || now.st_dev != device_ || now.st_ino != inode_) concurrent(target_);
    if (renameat2Compat(temp_, target_, kExchange) == 0) {
        struct stat back {};
        if (::lstat(temp_.c_str(), &back) != 0 || back.st_dev != device_ || back.st_ino != inode_) {
            // Another run swapped its result in between the check and the swap: give it back.
            if (renameat2Compat(temp_, target_, kExchange) == 0) concurrent(target_);
        }
        committed_ = true;  // temp_ now holds the old result, removed by commit()
        return;
    }
    int err = errno;
    if (err == ENOENT) concurrent(target_);
    if (err == EXDEV || err == EBUSY) {  // a mount point after all: move the files in
        inPlace_ = true;
        commitInPlace();
        return;
    }
    if (err != EINVAL && err != ENOSYS)
        throw InputError(
            target_.string(), 0, "",
            "cannot move the new result " + temp_.string() + " into place: " + std::strerror(err));
    // No RENAME_EXCHANGE on this file system: move the old folder aside first.
    const fs::path old = freshSibling(target_, ".old-");
    SignalCleanup::add(old);
    if (::rename(target_.c_str(), old.c_str()) != 0) {
        err = errno;
        SignalCleanup::remove(old);
        if (err == ENOENT) concurrent(target_);
        throw InputError(
            target_.string(), 0, "",
            "cannot move the old folder aside to " + old.string() + ": " + std::strerror(err));
    }
    if (::rename(temp_.c_str(), target_.c_str()) != 0) {
        err = errno;
        std::error_code ec;
        if (err == EEXIST || err == ENOTEMPTY) {  // another run's result arrived meanwhile
            fs::remove_all(old, ec);
            SignalCleanup::remove(old);
            concurrent(target_);
        }
        const bool restored = ::rename(old.c_str(), target_.c_str()) == 0;
        SignalCleanup::remove(old);
        throw InputError(target_.string(), 0, "",
                         "cannot move the new result " + temp_.string() +
                             " into place: " + std::strerror(err) +
                             (restored ? "" : "; the old folder is at " + old.string()));
    }
    committed_ = true;
    // commit() removes temp_: make it the old folder
    SignalCleanup::remove(temp_);
    temp_ = old;
}

void AtomicDirectory::commitInPlace() {
    // One in-place commit at a time per folder.
    const int fd = ::open(target_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) concurrent(target_);
    struct Unlock {
        int fd;
        ~Unlock() { ::close(fd); }
    } unlock{fd};
    ::flock(fd, LOCK_EX);
    const fs::path manifest = target_ / kManifest;
    std::error_code ec;
    const bool present = fs::is_regular_file(manifest, ec);
    const std::string nowText = present ? readFileOrEmpty(manifest) : "";
    if (nowText != oldManifest_ || fileId(manifest) != oldManifestId_) concurrent(target_);
    // 1. the old result's files (a result from before manifests: its known names)
    const Owned old =
        present ? parseManifestIn(target_, oldManifest_, true) : legacyResult(target_);
    for (const std::string& f : old.files) fs::remove(target_ / f, ec);
    for (const std::string& f : old.added) fs::remove(target_ / f, ec);
    if (old.manifest || !old.later.empty()) fs::remove(target_ / kAdditions, ec);
    std::vector<std::string> folders(old.folders.begin(), old.folders.end());
    folders.insert(folders.end(), old.addedFolders.begin(), old.addedFolders.end());
    for (const std::string& l : old.later)  // a later folder once empty (files of the user's stay)
        if (fs::is_directory(fs::symlink_status(target_ / l, ec))) folders.push_back(l);
    std::sort(folders.begin(), folders.end(),
              [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
    for (const std::string& d : folders) fs::remove(target_ / d, ec);  // if empty
    // 2. the new manifest, then the files it lists, each renamed into place
    moveFile(temp_ / kManifest, manifest);
    for (const std::string& rel : filesBelow(temp_)) {
        const fs::path to = target_ / rel;
        fs::create_directories(to.parent_path(), ec);
        moveFile(temp_ / rel, to);
    }
    committed_ = true;
}

}  // namespace exotendon
