// Every one of the 2^32 float bit patterns as a grey RGB pixel and in one channel beside fixed
// companions (the channel and companion set rotate with the pattern), checked for every property
// in check_pixel. Minutes of CPU: registered with the `stress` label, outside the default run.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "exact_rgbe.hpp"
#include "float_patterns.hpp"

namespace radiance::numeric {
namespace {

TEST(PixelNumericsStress, EveryFloatPattern) {
    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    std::atomic<uint64_t> failed{0};
    std::mutex mutex;
    std::vector<std::string> first;
    auto work = [&](uint64_t begin, uint64_t end) {
        float px[3];
        for (uint64_t u = begin; u < end; ++u) {
            const float v = float_from_bits(static_cast<uint32_t>(u));
            grey_pixel(v, 3, px);
            std::string f = check_pixel(px, 3);
            if (f.empty()) {
                const auto& sets = companion_sets();
                channel_pixel(v, static_cast<int>(u % 3), sets[(u / 3) % sets.size()], 3, px);
                f = check_pixel(px, 3);
            }
            if (!f.empty()) {
                ++failed;
                std::lock_guard<std::mutex> lock(mutex);
                if (first.size() < 10) first.push_back(f);
            }
        }
    };
    std::vector<std::thread> pool;
    const uint64_t total = uint64_t(1) << 32, per = total / threads + 1;
    for (unsigned t = 0; t < threads; ++t)
        pool.emplace_back(work, t * per, std::min(total, (t + 1) * per));
    for (std::thread& t : pool) t.join();
    std::string report;
    for (const std::string& f : first) report += "  " + f + "\n";
    EXPECT_EQ(failed.load(), 0u) << report;
}

}  // namespace
}  // namespace radiance::numeric
