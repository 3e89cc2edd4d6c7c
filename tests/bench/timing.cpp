// SPDX-License-Identifier: Apache-2.0
#include "timing.hpp"

#include <chrono>

namespace bench {

std::vector<double> time_runs(const RepeatPolicy& policy,
                              const std::function<bool(std::string*)>& run, std::string* error,
                              const std::function<void()>& before_each) {
    using Clock = std::chrono::steady_clock;
    if (before_each) before_each();
    if (!run(error)) return {};
    std::vector<double> seconds;
    double total = 0;
    while (static_cast<int>(seconds.size()) < policy.max_runs &&
           (static_cast<int>(seconds.size()) < policy.min_runs || total < policy.min_seconds)) {
        if (before_each) before_each();
        const auto start = Clock::now();
        if (!run(error)) return {};
        const double s = std::chrono::duration<double>(Clock::now() - start).count();
        seconds.push_back(s);
        total += s;
    }
    return seconds;
}

}  // namespace bench
