// SPDX-License-Identifier: Apache-2.0
// Repeating a measurement: one untimed warm-up run (page cache, lazy plugin loading, instruction
// cache), then timed runs until both a minimum count and a minimum total time are reached, so tiny
// inputs get enough samples to rise above clock noise.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace bench {

struct RepeatPolicy {
    int min_runs = 3;
    double min_seconds = 0.2;  // keep running until the timed runs add up to this
    int max_runs = 2000;
};

// `run` returns false and fills *error to stop at the first failure. The result holds one
// duration in seconds per timed run; it is empty on failure. `before_each`, when given, runs
// untimed before every run.
std::vector<double> time_runs(const RepeatPolicy& policy,
                              const std::function<bool(std::string*)>& run, std::string* error,
                              const std::function<void()>& before_each = nullptr);

}  // namespace bench
