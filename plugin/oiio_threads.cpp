// SPDX-License-Identifier: Apache-2.0
#include "oiio_threads.hpp"

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/thread.h>

#include <algorithm>
#include <utility>

namespace radiance_plugin {
namespace {

class OiioExecutor final : public radiance::Executor {
public:
    void submit(std::function<void()> task) override {
        OIIO::thread_pool* pool = OIIO::default_thread_pool();
        // With no idle worker the task would run late (or, in a pool of none, here and now): the
        // caller is better off doing that share itself, which the library arranges for any task
        // that does not start. This also keeps the tasks left queued after a read, which find
        // nothing to do, few. (OIIO never unloads a plugin it has catalogued, so a queued task
        // never outlives this code.)
        if (pool->size() < 1 || pool->idle() < 1) return;
        pool->push([task = std::move(task)](int /*thread id*/) { task(); });
    }
};

}  // namespace

int thread_count(int own_setting) {
    int threads = own_setting;
    if (threads == 0) OIIO::getattribute("threads", threads);
    return std::max(threads, 0);
}

std::shared_ptr<radiance::Executor> oiio_executor() {
    static const auto executor = std::make_shared<OiioExecutor>();
    return executor;
}

}  // namespace radiance_plugin
