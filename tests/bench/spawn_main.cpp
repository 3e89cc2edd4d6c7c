// SPDX-License-Identifier: Apache-2.0
// radiance-bench-spawn: run a program, then print its wall time and peak resident set as one JSON
// line. The benchmark times whole Radiance programs (pvalue) through it.
//
//   radiance-bench-spawn [--stdout FILE] PROGRAM ARGS...
//
// It is a separate, tiny executable because Linux hands a child its parent's resident-set
// high-water mark: ru_maxrss survives fork and exec. Spawned from a large process (the Python
// driver, or radiance-bench with OpenImageIO loaded), a small program would report the parent's
// size; spawned from this one, the figure is the program's own (plus this launcher's few MB).
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>

#include "earlier_output.hpp"
#include "json_line.hpp"

int main(int argc, char** argv) {
    int first = 1;
    const char* stdout_path = nullptr;
    if (argc > 2 && std::strcmp(argv[1], "--stdout") == 0) {
        stdout_path = argv[2];
        first = 3;
    }
    if (first >= argc) {
        std::fprintf(stderr, "usage: radiance-bench-spawn [--stdout FILE] PROGRAM ARGS...\n");
        return 2;
    }
    if (stdout_path) bench::remove_earlier_output(stdout_path);  // untimed, as for encoders
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid < 0) {
        std::perror("radiance-bench-spawn: fork");
        return 2;
    }
    if (pid == 0) {
        if (stdout_path) {
            const int fd = open(stdout_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (fd < 0 || dup2(fd, STDOUT_FILENO) < 0) {
                std::perror(stdout_path);
                _exit(127);
            }
            close(fd);
        }
        execv(argv[first], argv + first);
        std::perror(argv[first]);
        _exit(127);
    }
    int status = 0;
    rusage usage{};
    if (wait4(pid, &status, 0, &usage) != pid) {
        std::perror("radiance-bench-spawn: wait4");
        return 2;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    bench::JsonLine json;
    json.add("seconds", seconds)
        .add("exit_status", exit_status)
        .add("rss_peak_kib", static_cast<int64_t>(usage.ru_maxrss));
    std::printf("%s\n", json.str().c_str());
    return exit_status;
}
