// SPDX-License-Identifier: Apache-2.0
// PictureReader's reads on several threads. Two ways to find where each thread starts:
//
// - From the new-RLE record starts (decode_from_markers). The data is cut into pieces of bytes;
//   each piece is decoded from the first record start found in it, at the row given by the
//   count of record starts before it. Finding these takes a pass at memory speed, where parsing
//   the scanlines before a piece takes about 0.4 of decoding them. The 4 bytes of a record start
//   can also occur inside a record, so a count larger than the scanlines is cut down by parsing
//   one more component after every candidate, until the count is right or all four components
//   parse; and the result is kept only if every piece began where the one before it ended, at
//   the row it assumed. It is tried only for outputs smaller than the last-level cache.
// - From the offset index (decode_in_chunks): chunks of rows, each found by parsing from the
//   furthest offset known. This serves every encoding, and it reports damage at the first bad
//   scanline, so it is also what runs when the first way gives up.
#include <algorithm>
#include <atomic>
#include <new>
#include <thread>

#include "float_scanline_decoder.hpp"
#include "memory_exhaustion.hpp"
#include "radiance/picture_reader.hpp"
#include "scanline_markers.hpp"
#include "worker_pool.hpp"

namespace radiance {
namespace {

// Pieces per thread: enough that a piece of slow-to-decode bytes does not leave the other
// threads idle at the end, few enough that each is long.
constexpr int kPiecesPerThread = 8;
constexpr int64_t kMinPieceBytes = 16 << 10;
// New-RLE records exist for these scanline lengths only.
constexpr int kMinNewRleLength = 8, kMaxNewRleLength = 32767;
constexpr int kComponents = 4;
// Outputs from this size decoded faster in chunks on the benchmark machine, two threads, best of
// 10 (markers against chunks): render_4k 23-27 against 23-24 ms, noise_4k 28-32 against 24-27.
// Smaller ones decode as fast or faster from markers (photo_MtTamWest: 1.0 against 1.6 ms).
constexpr int64_t kMostMarkerOutputBytes = int64_t(32) << 20;

// A possible record start, and where the parse of its record has got to: the components
// confirmed so far end there.
struct Candidate {
    int64_t at, parsed_to;
};

struct Piece {
    int64_t from = 0, to = 0;  // its bytes
    std::vector<Candidate> candidates;
    // candidates.size() after each round of confirming: kept[0] as found, kept[k] with k
    // components parsed. Each round's figure is read by every thread after the round.
    int64_t kept[kComponents + 1] = {};
    // From all pieces' candidates: the first at or after `from`, the row it begins if every
    // candidate before it is real, and where this piece's rows and bytes end.
    int64_t start = 0, limit = 0;
    int first_row = 0, row_limit = 0;
    // The decoding: the end of each row decoded.
    std::vector<int64_t> ends;
};

// Candidates beyond the scanlines still to be read, after `round` rounds of confirming.
int64_t surplus(const std::vector<Piece>& pieces, int round, int rows) {
    int64_t found = 0;
    for (const Piece& p : pieces) found += p.kept[round];
    return found - rows;
}

// Fills in each piece's start, limit and rows from the candidates that survived.
void place_pieces(std::vector<Piece>& pieces, int begin, int end, int64_t data_end) {
    int64_t next = data_end;
    for (auto p = pieces.rbegin(); p != pieces.rend(); ++p) {
        p->limit = next;
        p->start = p->candidates.empty() ? next : p->candidates.front().at;
        next = p->start;
    }
    int64_t row = begin;
    for (Piece& p : pieces) {
        p.first_row = static_cast<int>(std::min<int64_t>(row, end));
        row += static_cast<int64_t>(p.candidates.size());
        p.row_limit = static_cast<int>(std::min<int64_t>(row, end));
    }
}

// Whether the pieces, every one of which parsed, taken in order decoded rows [begin, end)
// exactly once each, every piece starting where the previous one's scanlines ended.
bool pieces_agree(const std::vector<Piece>& pieces, int begin, int end, int64_t first_offset) {
    int row = begin;
    int64_t offset = first_offset;
    for (const Piece& p : pieces) {
        if (p.first_row == p.row_limit) continue;  // it has no rows to decode
        if (p.start != offset || p.first_row != row) return false;
        row += static_cast<int>(p.ends.size());
        if (!p.ends.empty()) offset = p.ends.back();
    }
    return row == end;
}

}  // namespace

void PictureReader::run_workers(int threads, const std::function<void(int)>& task) {
    std::lock_guard<std::mutex> lock(pool_mutex_);
    if (!pool_ || pool_->size() != threads) pool_ = std::make_unique<WorkerPool>(threads);
    pool_->run(task);
}

bool PictureReader::indexed_through(int s) {
    std::lock_guard<std::mutex> lock(index_mutex_);
    return static_cast<int>(offsets_.size()) > s;
}

bool PictureReader::decode_from_markers(int begin, int end, float* out, int64_t row_stride,
                                        OutputCaching caching, int threads) {
    const int length = scanline_length();
    const uint8_t* data = source_->contiguous();
    // Pieces run to the end of the data, so the read must too; a complete index makes this
    // pass pointless.
    const int64_t output_bytes = int64_t(end - begin) * row_stride * int64_t(sizeof(float));
    if (!data || output_bytes >= kMostMarkerOutputBytes || format_.model == ColourModel::Spectral ||
        length < kMinNewRleLength || length > kMaxNewRleLength || end != scanline_count() ||
        indexed_through(end) || !index_through(begin).ok())
        return false;
    const auto size = static_cast<size_t>(source_->size());
    const ScanlineMarker marker = new_rle_marker(length);
    const int64_t first = scanline_offset(begin);
    if (size - static_cast<size_t>(first) < 4 ||
        !std::equal(marker.bytes, marker.bytes + 4, data + first))
        return false;  // not a new-RLE record: its encoding has no markers to find

    const int64_t bytes = static_cast<int64_t>(size) - first;
    const int count = static_cast<int>(
        std::clamp<int64_t>(bytes / kMinPieceBytes, 1, int64_t(threads) * kPiecesPerThread));
    std::vector<Piece> pieces(static_cast<size_t>(count));
    for (int j = 0; j < count; ++j) {
        pieces[static_cast<size_t>(j)].from = first + bytes * j / count;
        pieces[static_cast<size_t>(j)].to = first + bytes * (j + 1) / count;
    }
    // Each component of a record takes at least 2 bytes per 127 pixels, so no piece holds more
    // records than this; more candidates than twice as many mean the data is not worth trying.
    const int64_t smallest_record = 4 + kComponents * 2 * ((length + 126) / 127);
    const auto most_candidates = [&](const Piece& p) {
        return static_cast<size_t>(2 * ((p.to - p.from) / smallest_record + 1));
    };

    SpinBarrier barrier(threads);
    std::atomic<bool> failed{false};
    bool usable = false;  // written by thread 0 between barriers
    std::atomic<int> next{0};
    // Runs one stage of thread t's share, turning running out of memory into giving up (an
    // exception must not skip the barriers the other threads wait at).
    auto guarded = [&](auto&& stage) {
        try {
            stage();
        } catch (const std::bad_alloc&) {
            failed = true;
        }
    };
    auto work = [&](int t) {
        guarded([&] {
            std::vector<int64_t> found;
            for (int j = t; j < count; j += threads) {
                Piece& p = pieces[static_cast<size_t>(j)];
                found.clear();
                if (!find_markers(data, size, static_cast<size_t>(p.from),
                                  static_cast<size_t>(p.to), marker, most_candidates(p), &found))
                    failed = true;
                for (int64_t at : found) p.candidates.push_back({at, at + 4});
                p.kept[0] = static_cast<int64_t>(p.candidates.size());
            }
        });
        barrier.wait();
        // Every thread reads the same figures here (nothing sets `failed` after the search), so
        // all take the same number of rounds.
        int round = 0;
        for (; !failed && round < kComponents && surplus(pieces, round, end - begin) > 0; ++round) {
            for (int j = t; j < count; j += threads) {
                Piece& p = pieces[static_cast<size_t>(j)];
                auto parses = [&](Candidate& c) {
                    ByteCursor in(*source_, c.parsed_to);
                    if (!skip_rle_component(in, length).ok()) return false;
                    c.parsed_to = in.offset();
                    return true;
                };
                auto kept = std::stable_partition(p.candidates.begin(), p.candidates.end(), parses);
                p.candidates.erase(kept, p.candidates.end());
                p.kept[round + 1] = static_cast<int64_t>(p.candidates.size());
            }
            barrier.wait();
        }
        if (t == 0) {
            usable = !failed && surplus(pieces, round, end - begin) == 0;
            if (usable) place_pieces(pieces, begin, end, static_cast<int64_t>(size));
        }
        barrier.wait();
        if (!usable) return;

        for (int j = next++; j < count && !failed; j = next++) {
            Piece& p = pieces[static_cast<size_t>(j)];
            if (p.first_row == p.row_limit) continue;
            const Status s = reporting_exhaustion(source_->name(), length, [&] {
                FloatScanlineDecoder decoder(format_, length, options_.decode_mode, caching);
                p.ends.reserve(static_cast<size_t>(p.row_limit - p.first_row));
                ByteCursor in(*source_, p.start);
                for (int row = p.first_row; row < p.row_limit && in.offset() < p.limit; ++row) {
                    RADIANCE_TRY(decoder.decode(in, out + int64_t(row - begin) * row_stride));
                    p.ends.push_back(in.offset());
                }
                return Status{};
            });
            if (!s.ok()) failed = true;
        }
    };
    run_workers(threads, work);
    if (!usable || failed || !pieces_agree(pieces, begin, end, first)) return false;

    // Keep what the pieces learnt about scanline starts for later reads.
    for (const Piece& p : pieces) record_offsets(p.first_row + 1, p.ends.data(), p.ends.size());
    return true;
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
