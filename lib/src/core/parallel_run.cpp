// SPDX-License-Identifier: Apache-2.0
#include "parallel_run.hpp"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

namespace radiance {
namespace {

// The library's own helpers, one set for the whole process. Threads start when a run first asks
// for more helpers than there are, and wait for work between runs; they are joined when the
// library is unloaded or the process exits, so none outlives the code it runs.
class SharedPool final : public Executor {
public:
    static SharedPool& instance() {
        static SharedPool pool;
        return pool;
    }
    ~SharedPool() override {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stopping_ = true;
        }
        wake_.notify_all();
        for (std::thread& t : threads_) t.join();
    }
    // At least `helpers` threads from now on.
    void reserve(int helpers) {
        std::lock_guard<std::mutex> lock(mutex_);
        while (static_cast<int>(threads_.size()) < helpers)
            threads_.emplace_back(&SharedPool::serve, this);
    }
    void submit(std::function<void()> task) override {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            queue_.push_back(std::move(task));
        }
        wake_.notify_one();
    }

private:
    SharedPool() = default;
    void serve() {
        for (;;) {
            std::function<void()> task;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
                if (stopping_) return;
                task = std::move(queue_.front());
                queue_.pop_front();
            }
            task();
        }
    }

    std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<std::function<void()>> queue_;
    std::vector<std::thread> threads_;
    bool stopping_ = false;
};

// One run's shares, claimed by the caller and by whichever helpers start while some are left.
// A helper that starts after the caller has closed the run touches nothing but this record, which
// it keeps alive.
class Run {
public:
    Run(const std::function<void(int)>& task, int workers) : task_(&task), workers_(workers) {}

    // Run shares until none is left.
    void take_shares() {
        for (int share; (share = claim()) >= 0;) {
            (*task_)(share);
            std::lock_guard<std::mutex> lock(mutex_);
            if (--active_ == 0 && closed_) finished_.notify_all();
        }
    }
    // No share starts after this; returns once those started have finished.
    void close() {
        std::unique_lock<std::mutex> lock(mutex_);
        closed_ = true;
        finished_.wait(lock, [this] { return active_ == 0; });
    }

private:
    int claim() {
        std::lock_guard<std::mutex> lock(mutex_);
        if (closed_ || next_ >= workers_) return -1;
        ++active_;
        return next_++;
    }

    const std::function<void(int)>* task_;
    const int workers_;
    std::mutex mutex_;
    std::condition_variable finished_;
    int next_ = 1;  // share 0 is the caller's
    int active_ = 0;
    bool closed_ = false;
};

}  // namespace

void run_parallel(const std::shared_ptr<Executor>& executor, int workers,
                  const std::function<void(int)>& task) {
    if (workers > 1) {
        Executor* helpers = executor.get();
        if (!helpers) {
            SharedPool& pool = SharedPool::instance();
            pool.reserve(workers - 1);
            helpers = &pool;
        }
        auto run = std::make_shared<Run>(task, workers);
        for (int k = 1; k < workers; ++k) helpers->submit([run] { run->take_shares(); });
        task(0);
        run->take_shares();
        run->close();
        return;
    }
    task(0);
}

int choose_threads(int requested, int items, int min_share) {
    // Asked once: glibc answers by reading a file in /sys, which cost every open of a small
    // picture more than its encoding did.
    static const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int wanted = requested > 0 ? requested : hardware;
    return std::max(1, std::min(wanted, items / std::max(1, min_share)));
}

}  // namespace radiance
