#pragma once
/// @file
/// A plain thread pool for independent tasks: task(i) for i = 0 … n−1 on `jobs` threads (the
/// calling thread one of them), each thread taking the next index. Results go into slots indexed
/// by i, so the outcome does not depend on the number of threads or their timing.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace exotendon {

/// Runs task(i) for every i < n on min(jobs, n) threads and returns when all are done. `task`
/// must not throw (catch inside and store the error in the slot of i).
template <class Task>
void parallelFor(std::size_t n, std::size_t jobs, Task&& task) {
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t i = next++; i < n; i = next++) task(i);
    };
    std::vector<std::thread> threads;
    for (std::size_t j = 1; j < std::min(jobs, n); ++j) threads.emplace_back(worker);
    worker();
    for (std::thread& t : threads) t.join();
}

}  // namespace exotendon
