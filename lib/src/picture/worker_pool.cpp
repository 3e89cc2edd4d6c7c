// SPDX-License-Identifier: Apache-2.0
#include "worker_pool.hpp"

#include <algorithm>

namespace radiance {

WorkerPool::WorkerPool(int threads) {
    for (int i = 1; i < threads; ++i) threads_.emplace_back(&WorkerPool::loop, this, i);
}

WorkerPool::~WorkerPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
    }
    start_.notify_all();
    for (std::thread& t : threads_) t.join();
}

void WorkerPool::run(const std::function<void(int)>& task) {
    if (threads_.empty()) {
        task(0);
        return;
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        task_ = &task;
        pending_ = static_cast<int>(threads_.size());
        ++generation_;
    }
    start_.notify_all();
    task(0);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return pending_ == 0; });
    task_ = nullptr;
}

void WorkerPool::loop(int index) {
    unsigned seen = 0;
    for (;;) {
        const std::function<void(int)>* task;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
            if (stopping_) return;
            seen = generation_;
            task = task_;
        }
        (*task)(index);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            --pending_;
        }
        done_.notify_one();
    }
}

int WorkerPool::choose(int requested, int items, int min_share) {
    const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int wanted = requested > 0 ? requested : hardware;
    return std::max(1, std::min(wanted, items / std::max(1, min_share)));
}

}  // namespace radiance
