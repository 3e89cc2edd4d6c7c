// SPDX-License-Identifier: Apache-2.0
// Internal: a few threads kept for the life of a reader or writer, so that work split into many
// small batches (small enough to stay in cache) does not pay for thread creation each time.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace radiance {

class WorkerPool {
public:
    // `threads` counts the calling thread, which always takes part: a pool of 1 starts nothing.
    explicit WorkerPool(int threads);
    ~WorkerPool();
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    int size() const { return static_cast<int>(threads_.size()) + 1; }
    // Run task(0) .. task(size() - 1), one per thread, and return when all are done.
    void run(const std::function<void(int)>& task);

    // The number of threads to use when `requested` are asked for (0 meaning one per hardware
    // thread) for `items` pieces of work of which each thread should get at least `min_share`.
    static int choose(int requested, int items, int min_share);

private:
    void loop(int index);

    std::vector<std::thread> threads_;
    std::mutex mutex_;
    std::condition_variable start_, done_;
    const std::function<void(int)>* task_ = nullptr;
    unsigned generation_ = 0;
    int pending_ = 0;
    bool stopping_ = false;
};

// Lets the threads of one WorkerPool::run wait for each other between the stages of a task. They
// spin, yielding, since the stages it separates are short.
class SpinBarrier {
public:
    explicit SpinBarrier(int threads) : threads_(threads) {}
    void wait() {
        const unsigned generation = generation_.load(std::memory_order_acquire);
        if (arrived_.fetch_add(1, std::memory_order_acq_rel) == threads_ - 1) {
            arrived_.store(0, std::memory_order_relaxed);
            generation_.fetch_add(1, std::memory_order_release);
            return;
        }
        while (generation_.load(std::memory_order_acquire) == generation) std::this_thread::yield();
    }

private:
    const int threads_;
    std::atomic<int> arrived_{0};
    std::atomic<unsigned> generation_{0};
};

}  // namespace radiance
