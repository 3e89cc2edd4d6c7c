// PictureReader's reads on several threads: chunks of rows, each found by parsing from the
// furthest offset known.
#include <algorithm>
#include <atomic>

#include "radiance/picture_reader.hpp"
#include "worker_pool.hpp"

namespace radiance {

void PictureReader::run_workers(int threads, const std::function<void(int)>& task) {
    std::lock_guard<std::mutex> lock(pool_mutex_);
    if (!pool_ || pool_->size() != threads) pool_ = std::make_unique<WorkerPool>(threads);
    pool_->run(task);
}

Status PictureReader::decode_in_chunks(int begin, int end, float* out, int64_t row_stride,
                                       OutputCaching caching, int threads) {
    // Workers take chunks in order. A chunk's start comes from the offset index: the worker
    // scans (parses without converting) from the furthest known offset to it, so scanning
    // overlaps with the other workers' decoding instead of preceding it.
    const int total = end - begin;
    const int chunk = std::max(16, std::min(256, total / (threads * 8)));
    const int chunks = (total + chunk - 1) / chunk;
    std::atomic<int> next{0};
    std::atomic<bool> failed{false};
    std::vector<Status> results(static_cast<size_t>(threads));
    auto work = [&](int t) {
        for (int c = next++; c < chunks && !failed; c = next++) {
            const int b = begin + c * chunk;
            const int e = std::min(end, b + chunk);
            Status s = index_through(b);
            if (s.ok()) {
                ByteCursor in(*source_, scanline_offset(b));
                s = decode_range(in, b, e, out + int64_t(b - begin) * row_stride, row_stride,
                                 caching);
            }
            if (!s.ok()) {
                results[static_cast<size_t>(t)] = std::move(s);
                failed = true;
            }
        }
    };
    run_workers(threads, work);
    for (Status& s : results)
        if (!s.ok()) return s;
    return {};
}

}  // namespace radiance
