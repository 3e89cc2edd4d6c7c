// SPDX-License-Identifier: Apache-2.0
#include "timed.hpp"

#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <deque>

#include "checks.hpp"
#include "layer_calls.hpp"
#include "prepare.hpp"
#include "raw_image.hpp"
#include "whole_calls.hpp"

namespace bench {
namespace {

// What the benchmarks read and write, alive for the whole run: every input's exact values (the
// encoders' input) and one decode output, as large as the largest picture, warmed once. Only one
// benchmark runs at a time, so the decoders share it.
struct Buffers {
    std::deque<FloatImage> exact;
    std::deque<std::vector<float>> layer_exact;
    std::vector<float> out;
};
Buffers& buffers() {
    static Buffers b;
    return b;
}

double best(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

benchmark::internal::Benchmark* add(const std::string& name,
                                    std::function<void(benchmark::State&)> run) {
    return benchmark::RegisterBenchmark(name.c_str(), std::move(run))
        ->Unit(benchmark::kMicrosecond)
        ->ComputeStatistics("best", best);
}

void time_decode(benchmark::State& state, const Peer& peer, const std::string& file, int threads,
                 size_t floats) {
    use_oiio_threads(threads);
    float* out = buffers().out.data();
    for (auto _ : state) {
        if (std::string e = decode_whole(peer, file, threads, out, floats); !e.empty()) {
            state.SkipWithError(e.c_str());
            break;
        }
        benchmark::ClobberMemory();
    }
}

void time_encode(benchmark::State& state, const Peer& peer, const FloatImage& image,
                 const std::string& file, int threads) {
    using Clock = std::chrono::steady_clock;
    use_oiio_threads(threads);
    for (auto _ : state) {
        remove_earlier_output(file);
        const auto start = Clock::now();
        const std::string e = encode_whole(peer, image, threads, file);
        const auto end = Clock::now();
        if (!e.empty()) {
            state.SkipWithError(e.c_str());
            break;
        }
        state.SetIterationTime(std::chrono::duration<double>(end - start).count());
    }
}

void time_layer_decode(benchmark::State& state, const Layer& layer, int threads) {
    float* out = buffers().out.data();
    for (auto _ : state) {
        if (std::string e = decode_layer_whole(layer, layer.file, threads, out); !e.empty()) {
            state.SkipWithError(e.c_str());
            break;
        }
        benchmark::ClobberMemory();
    }
}

void time_layer_encode(benchmark::State& state, const Layer& layer,
                       const std::vector<float>& values, const std::string& file) {
    using Clock = std::chrono::steady_clock;
    for (auto _ : state) {
        remove_earlier_output(file);
        const auto start = Clock::now();
        const std::string e = encode_layer_whole(layer, values, file);
        const auto end = Clock::now();
        if (!e.empty()) {
            state.SkipWithError(e.c_str());
            break;
        }
        state.SetIterationTime(std::chrono::duration<double>(end - start).count());
    }
}

void time_open_close(benchmark::State& state, const Peer& peer, const std::string& file,
                     int threads) {
    use_oiio_threads(threads);
    for (auto _ : state) {
        if (std::string e = open_close(peer, file, threads); !e.empty()) {
            state.SkipWithError(e.c_str());
            break;
        }
    }
}

// The file's bytes as the decoders find them: mapped from the page cache, every page present.
class MappedFile {
public:
    explicit MappedFile(const std::string& path) {
        const int fd = open(path.c_str(), O_RDONLY);
        if (fd < 0) return;
        size_ = static_cast<size_t>(lseek(fd, 0, SEEK_END));
        void* p = mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
        close(fd);
        if (p != MAP_FAILED) data_ = static_cast<const uint8_t*>(p);
    }
    ~MappedFile() {
        if (data_) munmap(const_cast<uint8_t*>(data_), size_);
    }
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    const uint8_t* data() const { return data_; }
    size_t size() const { return size_; }

private:
    const uint8_t* data_ = nullptr;
    size_t size_ = 0;
};

void time_limit(benchmark::State& state, const std::string& file, size_t floats) {
    const MappedFile in(file);
    if (!in.data()) {
        state.SkipWithError((file + ": cannot be mapped").c_str());
        return;
    }
    std::vector<float> bytes_copy = warmed_buffer(in.size() / sizeof(float) + 1);
    float* out = buffers().out.data();
    for (auto _ : state) {
        std::memcpy(bytes_copy.data(), in.data(), in.size());
        std::memset(out, 0x3f, floats * sizeof(float));
        benchmark::DoNotOptimize(bytes_copy.data());
        benchmark::DoNotOptimize(out);
        benchmark::ClobberMemory();
    }
}

}  // namespace

std::string benchmark_name(const std::string& op, const Input& input, const std::string& peer,
                           int threads) {
    return op + "/" + input.name + "/" + peer + "/threads:" + std::to_string(threads);
}

std::string register_benchmarks(const Manifest& manifest, const nlohmann::json& checks) {
    const auto passed = [&](const std::string& name) {
        return !manifest.checks || (checks.contains(name) && !checks[name].contains("error"));
    };
    const auto wanted = [&](const Peer& peer, int threads) {
        return manifest.wants(peer.key) && (!peer.one_thread || threads == 1);
    };
    size_t largest = 0;
    for (const Input& input : manifest.inputs) {
        FloatImage& exact = buffers().exact.emplace_back();
        if (std::string e = load_raw_rgb(input.exact, input.width, input.height, &exact);
            !e.empty())
            return e;
        largest = std::max(largest, exact.rgb.size());
        const size_t floats = exact.rgb.size();
        for (const int t : manifest.threads) {
            for (const Peer& peer : decode_peers(input.openexr)) {
                if (!wanted(peer, t)) continue;
                const std::string name = benchmark_name("decode", input, peer.key, t);
                const std::string file =
                    peer.openexr() ? openexr_reference(manifest, input, peer) : input.picture;
                if (passed(name))
                    add(name, [=](benchmark::State& s) {
                        time_decode(s, peer, file, t, floats);
                    })->UseRealTime();
            }
            for (const Peer& peer : encode_peers(input.openexr)) {
                if (!wanted(peer, t)) continue;
                const std::string name = benchmark_name("encode", input, peer.key, t);
                // Not the checked output: that one stays for comparing the bytes of 1 and 2
                // threads.
                const std::string file =
                    output_path(manifest, input.name + "/timed-" + peer.key +
                                              (peer.openexr() ? ".exr" : ".hdr"));
                const FloatImage* image = &exact;
                if (passed(name))
                    add(name, [=](benchmark::State& s) {
                        time_encode(s, peer, *image, file, t);
                    })->UseManualTime();
            }
            for (const Peer& peer : open_close_peers()) {
                if (!wanted(peer, t)) continue;
                const std::string name = benchmark_name("open", input, peer.key, t);
                const std::string file = input.picture;
                if (passed(name))
                    add(name, [=](benchmark::State& s) {
                        time_open_close(s, peer, file, t);
                    })->UseRealTime();
            }
        }
        if (input.limit && manifest.wants("memcpy+memset")) {
            const std::string file = input.picture;
            add(benchmark_name("limit", input, "memcpy+memset", 1), [=](benchmark::State& s) {
                time_limit(s, file, floats);
            })->UseRealTime();
        }
    }
    // The layers: the library's decode on each thread count (the readers' own threads, from the
    // library's shared pool), its encode on one (the writers take no thread count), and the same
    // limit as the pictures'.
    for (const Layer& layer : manifest.layers) {
        std::vector<float>& exact = buffers().layer_exact.emplace_back();
        if (std::string e = load_layer_floats(layer.exact, layer, &exact); !e.empty()) return e;
        largest = std::max(largest, layer.floats());
        for (const int t : manifest.threads) {
            const std::string decode = "decode/" + layer.name + "/lib/threads:" + std::to_string(t);
            if (manifest.wants("lib") && passed(decode))
                add(decode, [=](benchmark::State& s) {
                    time_layer_decode(s, layer, t);
                })->UseRealTime();
        }
        const std::string encode = "encode/" + layer.name + "/lib/threads:1";
        const std::string file = output_path(
            manifest, layer.name + "/timed-lib" + (layer.kind == "depth" ? ".dpt" : ".nrm"));
        const std::vector<float>* values = &exact;
        if (manifest.wants("lib") && passed(encode))
            add(encode, [=](benchmark::State& s) {
                time_layer_encode(s, layer, *values, file);
            })->UseManualTime();
        if (manifest.wants("memcpy+memset")) {
            const size_t floats = layer.floats();
            add("limit/" + layer.name + "/memcpy+memset/threads:1", [=](benchmark::State& s) {
                time_limit(s, layer.file, floats);
            })->UseRealTime();
        }
    }
    buffers().out = warmed_buffer(largest);
    return "";
}

}  // namespace bench
