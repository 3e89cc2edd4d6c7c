// SPDX-License-Identifier: Apache-2.0
// What the threading tests of pictures and layers share: the process's thread count, and
// executors that do each thing executor.hpp allows: serve a host's own thread, drop every task,
// run each at once on the caller, or hold them all until after the read or write has returned.
#pragma once

#include <dirent.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "radiance/executor.hpp"

namespace radiance::test {

// The threads of this process, from the kernel's list of them; -1 without /proc.
inline int thread_count() {
    DIR* dir = opendir("/proc/self/task");
    if (!dir) return -1;
    int n = 0;
    while (dirent* e = readdir(dir))
        if (e->d_name[0] != '.') ++n;
    closedir(dir);
    return n;
}

// thread_count() once it is at most `most` or two seconds have passed. A thread that std::thread
// has joined can still be listed for a moment: under qemu-user it wakes its joiner before its host
// thread ends. The pool's threads never end, so a pool that grew too much still fails.
inline int thread_count_settled(int most) {
    int n = thread_count();
    for (int wait = 0; n > most && wait < 200; ++wait) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        n = thread_count();
    }
    return n;
}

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
