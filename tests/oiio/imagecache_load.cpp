// SPDX-License-Identifier: Apache-2.0
// The ImageCache load check's reader (check_imagecache_load.py makes the pictures and Radiance's
// decodes of them): several host threads read the pictures of a manifest, each in its own order
// (every thread the small ones, two threads each large one), in strips and windows of random
// size, through one ImageCache much smaller than the pictures, and compare every value with
// Radiance's. Prints one line of key=value results; exits 1 when a
// value differs or a read fails.
//
//   imagecache_load MANIFEST THREADS CACHE_MB OPEN_FILES
//   manifest lines: PICTURE REFERENCE WIDTH HEIGHT CHANNELS (REFERENCE: float32, file order)
#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/imageio.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "radiance_oiio/register_format.hpp"

namespace {

constexpr int64_t kLargePixels = int64_t(1) << 18;
constexpr int kMostRows = 64;

struct Picture {
    std::string path, reference;
    int width = 0, height = 0, channels = 0;
};

// A line of /proc/self/status (VmRSS, VmHWM) in MiB.
double status_mib(const char* key) {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.compare(0, std::strlen(key), key) == 0)
            return std::stod(line.substr(std::strlen(key) + 1)) / 1024.0;
    return -1;
}

struct Results {
    std::mutex mutex;
    std::string first_problem;
    std::atomic<long> problems{0}, reads{0}, values{0};
    void problem(const std::string& what) {
        if (problems++ == 0) {
            std::lock_guard<std::mutex> lock(mutex);
            first_problem = what;
        }
    }
};

// Rows [y0, y1) and columns [x0, x1) of one picture through the cache, against the reference.
void check_window(OIIO::ImageCache& cache, const Picture& p, int fd, int x0, int x1, int y0, int y1,
                  std::vector<float>& ours, std::vector<float>& theirs, Results& r) {
    const size_t row = size_t(x1 - x0) * size_t(p.channels);
    ours.assign(row * size_t(y1 - y0), -1.0f);
    if (!cache.get_pixels(OIIO::ustring(p.path), 0, 0, x0, x1, y0, y1, 0, 1, 0, p.channels,
                          OIIO::TypeDesc::FLOAT, ours.data())) {
        r.problem(p.path + ": " + cache.geterror());
        return;
    }
    ++r.reads;
    theirs.resize(ours.size());
    for (int y = y0; y < y1; ++y) {
        const off_t at =
            off_t((size_t(y) * size_t(p.width) + size_t(x0)) * size_t(p.channels) * sizeof(float));
        const size_t bytes = row * sizeof(float);
        if (pread(fd, theirs.data() + row * size_t(y - y0), bytes, at) != ssize_t(bytes)) {
            r.problem(p.reference + ": short read");
            return;
        }
    }
    if (std::memcmp(ours.data(), theirs.data(), ours.size() * sizeof(float)) != 0) {
        size_t i = 0;
        while (std::memcmp(&ours[i], &theirs[i], sizeof(float)) == 0) ++i;
        std::ostringstream what;
        what << p.path << ": value " << i % size_t(p.channels) << " of pixel ("
             << x0 + int(i / size_t(p.channels) % size_t(x1 - x0)) << ", " << y0 + int(i / row)
             << ") is " << ours[i] << ", Radiance's " << theirs[i];
        r.problem(what.str());
    }
    r.values += long(ours.size());
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: %s MANIFEST THREADS CACHE_MB OPEN_FILES\n", argv[0]);
        return 2;
    }
    radiance_oiio::register_format();
    std::vector<Picture> pictures;
    std::ifstream manifest(argv[1]);
    for (Picture p; manifest >> p.path >> p.reference >> p.width >> p.height >> p.channels;)
        pictures.push_back(p);
    const int threads = std::stoi(argv[2]);

    auto cache = OIIO::ImageCache::create(false);  // a shared_ptr from OIIO 3.0
    cache->attribute("max_memory_MB", std::stof(argv[3]));
    cache->attribute("max_open_files", std::stoi(argv[4]));
    cache->attribute("autotile", 64);
    const double rss_before = status_mib("VmRSS:");

    Results results;
    std::vector<std::thread> readers;
    for (int t = 0; t < threads; ++t)
        readers.emplace_back([&, t] {
            std::mt19937 rng(unsigned(t) * 7919u + 1u);
            std::vector<size_t> order(pictures.size());
            for (size_t i = 0; i < order.size(); ++i) order[i] = i;
            std::shuffle(order.begin(), order.end(), rng);
            std::vector<float> ours, theirs;
            for (size_t i : order) {
                const Picture& p = pictures[i];
                // Every thread reads the small pictures; two threads each large one.
                if (int64_t(p.width) * p.height > kLargePixels && (i + size_t(t)) % 4 != 0)
                    continue;
                const int fd = open(p.reference.c_str(), O_RDONLY);
                if (fd < 0) {
                    results.problem(p.reference + ": cannot open");
                    continue;
                }
                // Whole-width strips top to bottom, then a few windows anywhere.
                for (int y = 0; y < p.height;) {
                    const int rows = std::min(p.height - y, 1 + int(rng() % kMostRows));
                    check_window(*cache, p, fd, 0, p.width, y, y + rows, ours, theirs, results);
                    y += rows;
                }
                for (int k = 0; k < 3; ++k) {
                    const int x0 = int(rng() % unsigned(p.width)),
                              y0 = int(rng() % unsigned(p.height));
                    const int x1 = x0 + 1 + int(rng() % unsigned(std::min(p.width - x0, 300)));
                    const int y1 = y0 + 1 + int(rng() % unsigned(std::min(p.height - y0, 100)));
                    check_window(*cache, p, fd, x0, x1, y0, y1, ours, theirs, results);
                }
                close(fd);
            }
        });
    for (auto& r : readers) r.join();

#ifdef __SANITIZE_ADDRESS__
    const int sanitized = 1;  // AddressSanitizer's own memory makes the RSS figures meaningless
#else
    const int sanitized = 0;
#endif
    std::printf(
        "pictures=%zu threads=%d reads=%ld values=%ld problems=%ld rss_before_mib=%.1f "
        "peak_rss_mib=%.1f sanitized=%d\n",
        pictures.size(), threads, results.reads.load(), results.values.load(),
        results.problems.load(), rss_before, status_mib("VmHWM:"), sanitized);
    if (results.problems) std::printf("first problem: %s\n", results.first_problem.c_str());
    OIIO::ImageCache::destroy(cache);
    return results.problems ? 1 : 0;
}
