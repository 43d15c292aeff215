#pragma once
/// @file
/// A plain thread pool for independent tasks: task(i) for i = 0 … n−1 on a number of threads (the
/// calling thread one of them), each thread taking the next index. Results go into slots indexed
/// by i, so the outcome does not depend on the number of threads or their timing.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace exotendon {

/// The threads to run `tasks` tasks on: `requested`, or one per core when 0; at most `tasks`, at
/// least 1.
inline unsigned threadCount(unsigned requested, std::size_t tasks) {
    const unsigned wanted = requested ? requested : std::thread::hardware_concurrency();
    return static_cast<unsigned>(
        std::max<std::size_t>(1, std::min<std::size_t>(wanted ? wanted : 1, tasks)));
}

/// Runs task(i) for every i < n on min(jobs, n) threads and returns when all are done. If a task
/// throws, the first exception is rethrown once every thread has finished (the tasks already
/// taken complete; the others still run).
template <class Task>
void parallelFor(std::size_t n, std::size_t jobs, Task&& task) {
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
    std::mutex errorMutex;
    auto worker = [&] {
        for (std::size_t i = next++; i < n; i = next++) {
            try {
                task(i);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(errorMutex);
                if (!error) error = std::current_exception();
            }
        }
    };
    std::vector<std::thread> threads;
    for (std::size_t j = 1; j < std::min(jobs, n); ++j) threads.emplace_back(worker);
    worker();
    for (std::thread& t : threads) t.join();
    if (error) std::rethrow_exception(error);
}

}  // namespace exotendon
