#include "simulation/threadpool.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace musb {

int effectiveThreads(int threads, int count)
{
    if (threads <= 0)
        threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return std::max(1, std::min(threads, count));
}

void parallelFor(int count, int threads, const std::function<void(int, int)> &task)
{
    const int n = effectiveThreads(threads, count);
    std::atomic<int> nextItem{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto work = [&](int worker) {
        for (int item = nextItem++; item < count; item = nextItem++) {
            try {
                task(worker, item);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(failureMutex);
                if (!failure)
                    failure = std::current_exception();
                nextItem = count; // stop handing out work
            }
        }
    };
    std::vector<std::thread> pool;
    for (int w = 1; w < n; ++w)
        pool.emplace_back(work, w);
    work(0);
    for (std::thread &t : pool)
        t.join();
    if (failure)
        std::rethrow_exception(failure);
}

} // namespace musb
