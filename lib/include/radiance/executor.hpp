// SPDX-License-Identifier: Apache-2.0
// Where the library's helper threads come from.
//
// A read or write that uses several threads runs on its caller plus helpers taken from an
// executor. By default that is one pool shared by the whole process, whose threads start when a
// read or write first asks for them, up to the largest thread count any asked for; no reader or
// writer owns a thread, so however many are open, the process gains no more than that. A host
// with a thread pool of its own (OpenImageIO's, for the plugin) passes an Executor that hands
// the work to it, and the library then starts no thread at all.
#pragma once

#include <functional>
#include <memory>

namespace radiance {

class Executor {
public:
    virtual ~Executor() = default;
    // Run `task` on some other thread when one is free. The task may also run late, on the
    // calling thread before submit returns, or never (dropped): the library gives every helper's
    // share of the work back to the caller when no helper has begun it, and never waits for a
    // task that has not started. So an executor may be busy, or be the pool the caller itself
    // runs on, without deadlock.
    virtual void submit(std::function<void()> task) = 0;
};

}  // namespace radiance
