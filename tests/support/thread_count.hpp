// SPDX-License-Identifier: Apache-2.0
// The threads of the test process, for the tests that bound them (pictures, layers, the plugin in
// a host).
#pragma once

#include <dirent.h>

#include <chrono>
#include <thread>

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

}  // namespace radiance::test
