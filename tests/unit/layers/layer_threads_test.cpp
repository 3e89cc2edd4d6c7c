// SPDX-License-Identifier: Apache-2.0
// Reads of render layers on several threads: the same values as on one, whatever the thread
// count, the source and what the executor does with its tasks (drop, run at once, run late);
// failures reported as one thread reports them; helpers asked for only when each would get
// min_pixels_per_thread pixels; and no thread gained per open reader.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "layer_test_util.hpp"
#include "radiance/depth_map.hpp"
#include "radiance/identifier_map.hpp"
#include "radiance/normal_map.hpp"
#include "radiance/zbuffer.hpp"
#include "test_executors.hpp"

namespace radiance {
namespace {

using test::thread_count;

// Over 2^20 pixels, so that 4 threads get their 2^18 each; a width that splits no piece of
// 2^14 pixels at a scanline's end.
constexpr int kWidth = 1000, kHeight = 1100;
constexpr int64_t kPixels = int64_t(kWidth) * kHeight;

// `count` random codes of `bytes` bytes each.
std::string random_codes(int64_t count, int bytes, uint32_t seed) {
    std::string out(static_cast<size_t>(count * bytes), '\0');
    uint32_t state = seed;
    for (char& c : out) {
        state = state * 1664525u + 1013904223u;
        c = static_cast<char>(state >> 24);
    }
    return out;
}

std::string map_file(const std::string& lines, int width, int height, int bytes) {
    return "#?RADIANCE\n" + lines + "\n-Y " + std::to_string(height) + " +X " +
           std::to_string(width) + "\n" +
           random_codes(int64_t(width) * height, bytes, static_cast<uint32_t>(width + bytes));
}

std::string depth_file(int width = kWidth, int height = kHeight) {
    return map_file(
        "VIEW= -vtv -vp 1 2 3 -vd 0 1 0 -vu 0 0 1 -vh 40 -vv 30\nREFDEPTH=2.5/m\n"
        "FORMAT=16-bit_encoded_depth\n",
        width, height, 2);
}
std::string normal_file(int width = kWidth, int height = kHeight) {
    return map_file("FORMAT=32-bit_encoded_normal\n", width, height, 4);
}
std::string identifier_file() {
    return map_file("FORMAT=24-bit_indexed_name\n", kWidth, kHeight, 3) +
           std::string("floor\0wall\0", 11);
}
std::string zbuffer_file() { return random_codes(kPixels, 4, 9); }

enum class Source { Memory, Callback };

std::shared_ptr<const ByteSource> source_of(const std::string& bytes, Source kind,
                                            int64_t size = -2) {
    if (kind == Source::Memory) return test::source_of(bytes);
    auto shared = std::make_shared<std::string>(bytes);
    return callback_source(
        [shared](int64_t offset, void* dst, size_t n, size_t* got) {
            const size_t at = std::min(shared->size(), static_cast<size_t>(offset));
            *got = std::min(n, shared->size() - at);
            std::memcpy(dst, shared->data() + at, *got);
            return Status();
        },
        size == -2 ? static_cast<int64_t>(bytes.size()) : size, "map");
}

// One way to read a layer: open `bytes` with `options` and read scanlines [begin, end) into
// bytes, or fail.
using Read = std::function<Status(std::shared_ptr<const ByteSource>, const LayerReaderOptions&,
                                  int begin, int end, std::vector<uint8_t>* out)>;

template <typename T>
T* sized(std::vector<uint8_t>* out, int64_t values) {
    out->assign(static_cast<size_t>(values) * sizeof(T), 0);
    return reinterpret_cast<T*>(out->data());
}

struct Layer {
    const char* name;
    std::string file;
    Read read;
};

const std::vector<Layer>& layers() {
    static const std::vector<Layer> all = [] {
        std::vector<Layer> l;
        l.push_back(
            {"depths", depth_file(), [](auto source, auto& options, int b, int e, auto* out) {
                 std::unique_ptr<DepthMapReader> r;
                 RADIANCE_TRY(DepthMapReader::open(source, options, &r));
                 return r->read_depths(b, e, sized<float>(out, int64_t(e - b) * kWidth));
             }});
        l.push_back({"world positions", depth_file(),
                     [](auto source, auto& options, int b, int e, auto* out) {
                         std::unique_ptr<DepthMapReader> r;
                         RADIANCE_TRY(DepthMapReader::open(source, options, &r));
                         return r->read_world_positions(
                             b, e, sized<float>(out, int64_t(e - b) * kWidth * 3));
                     }});
        l.push_back(
            {"normals", normal_file(), [](auto source, auto& options, int b, int e, auto* out) {
                 std::unique_ptr<NormalMapReader> r;
                 RADIANCE_TRY(NormalMapReader::open(source, options, &r));
                 return r->read_normals(b, e, sized<float>(out, int64_t(e - b) * kWidth * 3));
             }});
        l.push_back({"identifiers", identifier_file(),
                     [](auto source, auto& options, int b, int e, auto* out) {
                         std::unique_ptr<IdentifierMapReader> r;
                         RADIANCE_TRY(IdentifierMapReader::open(source, options, &r));
                         return r->read_indices(b, e,
                                                sized<uint32_t>(out, int64_t(e - b) * kWidth));
                     }});
        l.push_back(
            {"z-buffer", zbuffer_file(), [](auto source, auto& options, int b, int e, auto* out) {
                 std::unique_ptr<ZBufferReader> r;
                 RADIANCE_TRY(ZBufferReader::open(
                     source, Resolution{kStandardOrientation, kWidth, kHeight}, options, &r));
                 return r->read_depths(b, e, sized<float>(out, int64_t(e - b) * kWidth));
             }});
        return l;
    }();
    return all;
}

LayerReaderOptions with_threads(int threads, std::shared_ptr<Executor> executor = nullptr) {
    LayerReaderOptions o;
    o.threads = threads;
    o.executor = std::move(executor);
    return o;
}

// Each layer, from each kind of source, whole and a range that starts and ends mid-piece: the
// bytes read with `options` must be those read on one thread.
void expect_one_thread_values(const LayerReaderOptions& options, const std::string& what) {
    for (const Layer& layer : layers())
        for (Source source : {Source::Memory, Source::Callback})
            for (auto [begin, end] : {std::pair<int, int>{0, kHeight}, {3, kHeight - 5}}) {
                SCOPED_TRACE(std::string(layer.name) + ", " + what +
                             (source == Source::Memory ? ", memory" : ", callback") + ", rows " +
                             std::to_string(begin) + ".." + std::to_string(end));
                // One thread's bytes, read once for every test (the source makes no difference
                // on one thread, so memory's do for both).
                static std::map<std::string, std::vector<uint8_t>> one_thread;
                const std::string key = std::string(layer.name) + " " + std::to_string(begin) +
                                        ".." + std::to_string(end);
                if (!one_thread.count(key)) {
                    const Status s = layer.read(source_of(layer.file, Source::Memory),
                                                with_threads(1), begin, end, &one_thread[key]);
                    ASSERT_TRUE(s.ok()) << s.describe();
                }
                std::vector<uint8_t> many;
                const Status s =
                    layer.read(source_of(layer.file, source), options, begin, end, &many);
                ASSERT_TRUE(s.ok()) << s.describe();
                EXPECT_TRUE(one_thread[key] == many);
            }
}

TEST(LayerThreads, TheValuesAreThoseOfOneThreadWhateverTheCount) {
    for (int threads : {2, 4, 0})
        expect_one_thread_values(with_threads(threads), std::to_string(threads) + " threads");
}

TEST(LayerThreads, TheValuesAreThoseOfOneThreadWhateverTheExecutorDoes) {
    const int before = thread_count();
    auto late = std::make_shared<test::LateExecutor>();
    for (const auto& [name, executor] :
         std::vector<std::pair<const char*, std::shared_ptr<Executor>>>{
             {"dropping", std::make_shared<test::DroppingExecutor>()},
             {"inline", std::make_shared<test::InlineExecutor>()},
             {"late", late}})
        for (int threads : {2, 4})
            expect_one_thread_values(
                with_threads(threads, executor),
                std::string(name) + " executor, " + std::to_string(threads) + " threads");
    late->run_all();  // tasks that start after their read has returned find nothing to do
    EXPECT_EQ(thread_count(), before);
}

TEST(LayerThreads, AHostExecutorGetsTheHelpersAndTheLibraryStartsNoThread) {
    auto host = std::make_shared<test::HostPool>();
    const int before = thread_count();
    expect_one_thread_values(with_threads(4, host), "host executor");
    EXPECT_EQ(thread_count(), before);
    EXPECT_GT(host->submitted(), 0) << "the reads asked the host for no help";
}

// Helpers only when each thread gets min_pixels_per_thread pixels, the caller included.
TEST(LayerThreads, SmallReadsStayOnTheCaller) {
    const std::string file = normal_file(kWidth, 512);  // 512 000 pixels: room for 1 helper
    auto helpers_asked = [&](int64_t min_pixels, int begin, int end) {
        auto host = std::make_shared<test::HostPool>();
        LayerReaderOptions o = with_threads(8, host);
        o.min_pixels_per_thread = min_pixels;
        std::unique_ptr<NormalMapReader> r;
        EXPECT_TRUE(NormalMapReader::open(test::source_of(file), o, &r).ok());
        std::vector<float> out(size_t(end - begin) * kWidth * 3);
        EXPECT_TRUE(r->read_normals(begin, end, out.data()).ok());
        return host->submitted();
    };
    EXPECT_EQ(helpers_asked(LayerReaderOptions().min_pixels_per_thread, 0, 512), 1);
    EXPECT_EQ(helpers_asked(LayerReaderOptions().min_pixels_per_thread, 0, 500), 0);
    EXPECT_EQ(helpers_asked(1 << 16, 0, 512), 7);  // 32 pieces of 2^14 pixels: 8 threads
    EXPECT_EQ(helpers_asked(0, 0, 1), 0);          // one piece is one thread's
}

// A source that ends early (its size unknown to the reader, so open cannot tell): the failure is
// the one a single thread meets, at the first piece that cannot be read.
TEST(LayerThreads, AFailureIsTheOneOneThreadReports) {
    const std::string file = depth_file();
    for (int64_t cut : {int64_t(file.size()) / 3, int64_t(file.size()) - 7})
        for (auto executor : std::vector<std::shared_ptr<Executor>>{
                 nullptr, std::make_shared<test::InlineExecutor>()}) {
            const std::string shorter = file.substr(0, static_cast<size_t>(cut));
            std::vector<float> out(static_cast<size_t>(kPixels));
            std::unique_ptr<DepthMapReader> one, four;
            ASSERT_TRUE(
                DepthMapReader::open(source_of(shorter, Source::Callback, -1), {}, &one).ok());
            ASSERT_TRUE(DepthMapReader::open(source_of(shorter, Source::Callback, -1),
                                             with_threads(4, executor), &four)
                            .ok());
            const Status expected = one->read_depths(0, kHeight, out.data());
            ASSERT_FALSE(expected.ok());
            EXPECT_EQ(expected.error().kind, ErrorKind::Truncated);
            const Status got = four->read_depths(0, kHeight, out.data());
            EXPECT_EQ(got.describe(), expected.describe());
        }
}

// 64 readers of each kind kept open, read on 4 threads: the process gains the pool's 3 helpers
// at most (fewer when earlier tests have started them), never a thread per reader.
TEST(LayerThreads, OpenReadersAddNoThreadsOfTheirOwn) {
    const int before = thread_count();
    ASSERT_GT(before, 0) << "no /proc/self/task here";
    const std::string depths = depth_file(), normals = normal_file();
    std::vector<std::unique_ptr<DepthMapReader>> d(64);
    std::vector<std::unique_ptr<NormalMapReader>> n(64);
    std::vector<float> out(size_t(kPixels) * 3);
    for (size_t i = 0; i < d.size(); ++i) {
        ASSERT_TRUE(DepthMapReader::open(test::source_of(depths), with_threads(4), &d[i]).ok());
        ASSERT_TRUE(d[i]->read_depths(0, kHeight, out.data()).ok());
        ASSERT_TRUE(NormalMapReader::open(test::source_of(normals), with_threads(4), &n[i]).ok());
        ASSERT_TRUE(n[i]->read_codes(0, kHeight / 2, reinterpret_cast<int32_t*>(out.data())).ok());
    }
    EXPECT_LE(test::thread_count_settled(before + 3), before + 3);
}

}  // namespace
}  // namespace radiance
