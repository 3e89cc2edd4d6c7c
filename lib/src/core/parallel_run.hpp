// SPDX-License-Identifier: Apache-2.0
// Internal: one multi-threaded step of a read or write, run on the caller and an executor's
// helpers. No reader or writer keeps threads of its own.
#pragma once

#include <functional>
#include <memory>

#include "radiance/executor.hpp"

namespace radiance {

// Run task(0) .. task(workers - 1), each exactly once, and return when all have returned.
// task(0) runs on the calling thread; the others on helpers from `executor` (null: the library's
// shared pool), or on the calling thread once it is done with task(0) for those no helper has
// begun. A task must therefore never wait for another: each takes its work from what is left,
// and whoever runs it then finds it done or not.
void run_parallel(const std::shared_ptr<Executor>& executor, int workers,
                  const std::function<void(int)>& task);

// The number of threads to use when `requested` are asked for (0 meaning one per hardware
// thread) for `items` pieces of work of which each thread should get at least `min_share`.
int choose_threads(int requested, int items, int min_share);

}  // namespace radiance
