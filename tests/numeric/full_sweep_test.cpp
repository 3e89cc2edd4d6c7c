// SPDX-License-Identifier: Apache-2.0
// Every one of the 2^32 float bit patterns as a grey RGB pixel and in one channel beside fixed
// companions (the channel and companion set rotate with the pattern), checked for every property
// in check_pixel. Minutes of CPU: registered with the `stress` label, outside the default run.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "float_patterns.hpp"
#include "pixel_checks.hpp"

namespace radiance::numeric {
namespace {

TEST(PixelNumericsStress, EveryFloatPattern) {
    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    std::atomic<uint64_t> failed{0};
    std::mutex mutex;
    std::vector<std::string> first;
    auto work = [&](uint64_t begin, uint64_t end) {
        float px[3];
        BatchCollector batch(3);  // the SIMD paths see every grey pixel too
        for (uint64_t u = begin; u < end; ++u) {
            const float v = float_from_bits(static_cast<uint32_t>(u));
            grey_pixel(v, 3, px);
            std::string f = check_pixel(px, 3);
            if (f.empty()) f = batch.add(px);
            if (f.empty()) {
                const auto& sets = companion_sets();
                channel_pixel(v, static_cast<int>(u % 3), sets[(u / 3) % sets.size()], 3, px);
                f = check_pixel(px, 3);
            }
            if (u + 1 == end && f.empty()) f = batch.flush();
            if (!f.empty()) {
                ++failed;
                std::lock_guard<std::mutex> lock(mutex);
                if (first.size() < 10) first.push_back(f);
            }
        }
    };
    // 256 blocks of 2^24 patterns handed out in turn, with progress on stdout: the sweep takes
    // long enough that someone watching wants to know how far it is.
    constexpr uint64_t kBlock = uint64_t(1) << 24;
    std::atomic<uint64_t> next_block{0}, blocks_done{0};
    auto worker = [&] {
        for (uint64_t b; (b = next_block++) < 256;) {
            work(b * kBlock, (b + 1) * kBlock);
            const uint64_t done = ++blocks_done;
            std::lock_guard<std::mutex> lock(mutex);
            std::printf("%llu/256 blocks checked, %llu failures\n",
                        static_cast<unsigned long long>(done),
                        static_cast<unsigned long long>(failed.load()));
            std::fflush(stdout);
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
    std::string report;
    for (const std::string& f : first) report += "  " + f + "\n";
    EXPECT_EQ(failed.load(), 0u) << report;
}

}  // namespace
}  // namespace radiance::numeric
