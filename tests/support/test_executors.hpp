// SPDX-License-Identifier: Apache-2.0
// What the threading tests of pictures and layers share: executors that do each thing
// executor.hpp allows: serve a host's own thread, drop every task, run each at once on the caller,
// or hold them all until after the read or write has returned.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "radiance/executor.hpp"
#include "thread_count.hpp"

namespace radiance::test {

// A host's pool: one thread of its own serving a queue.
class HostPool final : public Executor {
public:
    HostPool() : thread_([this] { serve(); }) {}
    ~HostPool() override {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stopping_ = true;
        }
        wake_.notify_all();
        thread_.join();
    }
    void submit(std::function<void()> task) override {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            queue_.push_back(std::move(task));
            ++submitted_;
        }
        wake_.notify_one();
    }
    int submitted() {
        std::lock_guard<std::mutex> lock(mutex_);
        return submitted_;
    }

private:
    void serve() {
        for (;;) {
            std::function<void()> task;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
                if (queue_.empty()) return;
                task = std::move(queue_.front());
                queue_.pop_front();
            }
            task();
        }
    }
    std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<std::function<void()>> queue_;
    int submitted_ = 0;
    bool stopping_ = false;
    std::thread thread_;
};

// Never runs a task.
class DroppingExecutor final : public Executor {
public:
    void submit(std::function<void()>) override {}
};

// Runs each task at once, on the thread that submits it.
class InlineExecutor final : public Executor {
public:
    void submit(std::function<void()> task) override { task(); }
};

// Holds the tasks until run_all(), after the read or write that submitted them has returned.
class LateExecutor final : public Executor {
public:
    void submit(std::function<void()> task) override { held_.push_back(std::move(task)); }
    void run_all() {
        for (auto& t : held_) t();
        held_.clear();
    }

private:
    std::vector<std::function<void()>> held_;
};

}  // namespace radiance::test
