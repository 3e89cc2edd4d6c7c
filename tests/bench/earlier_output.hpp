// SPDX-License-Identifier: Apache-2.0
// Encoders are timed writing a new file: overwriting the previous run's output would add the file
// system's truncation of it (on ext4 several milliseconds for a few MB, and more for peers that
// write in small pieces), which is no part of encoding. Used by radiance-bench before each encode
// and by radiance-bench-spawn before running a program, so it is header-only (the launcher links
// nothing else of the benchmark).
#pragma once

#include <sys/stat.h>
#include <unistd.h>

namespace bench {

// Remove `path` if it is a regular file; never a device such as /dev/null.
inline void remove_earlier_output(const char* path) {
    struct stat st {};
    if (lstat(path, &st) == 0 && S_ISREG(st.st_mode)) unlink(path);
}

}  // namespace bench
