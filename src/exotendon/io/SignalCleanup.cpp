#include "exotendon/io/SignalCleanup.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <iostream>
#include <set>
#include <string>
#include <thread>

namespace exotendon {

namespace fs = std::filesystem;

namespace {

std::recursive_mutex& registryMutex() {
    static std::recursive_mutex m;
    return m;
}

std::set<fs::path>& registry() {
    static std::set<fs::path> paths;
    return paths;
}

int signalPipe[2] = {-1, -1};
bool isInstalled = false;

extern "C" void onSignal(int sig) {
    const int saved = errno;
    const unsigned char byte = static_cast<unsigned char>(sig);
    ssize_t ignored = ::write(signalPipe[1], &byte, 1);
    (void)ignored;
    errno = saved;
}

const char* signalName(int sig) {
    switch (sig) {
        case SIGINT:
            return "SIGINT";
        case SIGTERM:
            return "SIGTERM";
        case SIGHUP:
            return "SIGHUP";
        default:
            return "signal";
    }
}

[[noreturn]] void cleanUpAndExit(int sig) {
    std::unique_lock<std::recursive_mutex> lock(registryMutex());
    std::string removed;
    for (const fs::path& p : registry()) {
        std::error_code ec;
        // A writer may still be adding files below p: retry a few times.
        for (int attempt = 0; attempt < 5; ++attempt) {
            fs::remove_all(p, ec);
            if (!fs::exists(fs::symlink_status(p, ec))) break;
        }
        removed += (removed.empty() ? "" : ", ") + p.string();
    }
    std::cerr << "\ninterrupted by " << signalName(sig) << " (" << sig << ")"
              << (removed.empty() ? std::string()
                                  : ": removed the unfinished output " + removed +
                                        "; any previous result is unchanged")
              << "\n"
              << std::flush;
    std::_Exit(128 + sig);
}

void watch() {
    while (true) {
        unsigned char byte = 0;
        const ssize_t n = ::read(signalPipe[0], &byte, 1);
        if (n == 1) cleanUpAndExit(byte);
        if (n < 0 && errno == EINTR) continue;
        return;  // the pipe is gone: nothing more to watch
    }
}

}  // namespace

void SignalCleanup::install() {
    std::lock_guard<std::recursive_mutex> lock(registryMutex());
    if (isInstalled) return;
    if (::pipe2(signalPipe, O_CLOEXEC) != 0) return;  // no cleanup, default signal actions
    std::thread(watch).detach();
    struct sigaction action;
    std::memset(&action, 0, sizeof action);
    action.sa_handler = onSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &action, nullptr);
    isInstalled = true;
}

bool SignalCleanup::installed() {
    std::lock_guard<std::recursive_mutex> lock(registryMutex());
    return isInstalled;
}

void SignalCleanup::add(const fs::path& path) {
    std::lock_guard<std::recursive_mutex> lock(registryMutex());
    registry().insert(path);
}

void SignalCleanup::remove(const fs::path& path) {
    std::lock_guard<std::recursive_mutex> lock(registryMutex());
    registry().erase(path);
}

std::unique_lock<std::recursive_mutex> SignalCleanup::hold() {
    return std::unique_lock<std::recursive_mutex>(registryMutex());
}

}  // namespace exotendon
