// SPDX-License-Identifier: Apache-2.0
// PictureReader's reads on several threads (the caller and helpers of run_parallel). Two ways to
// find where each thread starts:
//
// - From the new-RLE record starts (decode_from_markers). The data is cut into pieces of bytes;
//   each piece is decoded from the first record start found in it, at the row given by the
//   count of record starts before it. Finding these takes a pass at memory speed, where parsing
//   the scanlines before a piece takes about 0.4 of decoding them. The 4 bytes of a record start
//   can also occur inside a record, so a count larger than the scanlines is cut down by parsing
//   one more component after every candidate, until the count is right or all four components
//   parse; and the result is kept only if every piece began where the one before it ended, at
//   the row it assumed. It is tried only for outputs under kMostMarkerOutputBytes. The search
//   runs over bytes in memory: those of a source that holds them, else a copy that each piece's
//   thread reads in as it searches.
// - From the offset index (decode_in_chunks): chunks of rows, each found by parsing from the
//   furthest offset known. This serves every encoding, and it reports damage at the first bad
//   scanline, so it is also what runs when the first way gives up.
#include <algorithm>
#include <atomic>
#include <functional>
#include <new>

#include "core/parallel_run.hpp"
#include "float_scanline_decoder.hpp"
#include "memory_exhaustion.hpp"
#include "picture_reader_impl.hpp"
#include "radiance/scanline_codec.hpp"
#include "scanline_markers.hpp"

namespace radiance {
namespace {

// Pieces per thread: enough that a piece of slow-to-decode bytes does not leave the other
// threads idle at the end, few enough that each is long.
constexpr int kPiecesPerThread = 8;
constexpr int64_t kMinPieceBytes = 16 << 10;
// New-RLE records exist for these scanline lengths only.
constexpr int kMinNewRleLength = 8, kMaxNewRleLength = 32767;
constexpr int kComponents = 4;
// Below this output size, finding the threads' starts from the markers beats parsing from one
// chunk to the next, which delays every thread but the first. From it on, decoding waits on
// memory either way and the marker pass over all the input (with the copy of a file's bytes) is a
// cost of its own, so the chunked read is as fast or faster. The bound also keeps that copy small,
// as a picture's encoded bytes are fewer than its floats.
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

bool PictureReader::Impl::decode_from_markers(int begin, int end, float* out, int64_t row_stride,
                                              OutputCaching caching, int threads) {
    const int length = scanline_length();
    // Pieces run to the end of the data, so the read must too; a complete index makes this
    // pass pointless.
    const int64_t output_bytes = int64_t(end - begin) * row_stride * int64_t(sizeof(float));
    if (output_bytes >= kMostMarkerOutputBytes || format_.model == ColourModel::Spectral ||
        length < kMinNewRleLength || length > kMaxNewRleLength || end != scanline_count() ||
        indexed_through(end) || source_->size() < 0 || !index_through(begin).ok())
        return false;
    const int64_t first = scanline_offset(begin);
    const int64_t bytes = source_->size() - first;
    const ScanlineMarker marker = new_rle_marker(length);
    uint8_t head[4];
    size_t got = 0;
    if (bytes < 4 || !source_->read_at(first, head, 4, &got).ok() || got < 4 ||
        !std::equal(marker.bytes, marker.bytes + 4, head))
        return false;  // not a new-RLE record: its encoding has no markers to find

    // The search needs the bytes in memory: a source that does not hold them (a file) is read
    // into one buffer, each piece by the thread that searches it. The output is smaller than
    // kMostMarkerOutputBytes, and the encoded data smaller than its floats, so this copy is too
    // unless other bytes follow the picture in the file; a copy too large to allocate leaves the
    // read to the chunks.
    const uint8_t* data = source_->contiguous();
    std::unique_ptr<uint8_t[]> copy;
    int64_t data_base = 0;  // the source offset of data[0]
    if (!data) {
        try {
            copy.reset(new uint8_t[static_cast<size_t>(bytes)]);
        } catch (const std::bad_alloc&) {
            return false;  // the chunked read needs far less
        }
        data = copy.get();
        data_base = first;
    }
    const auto size = static_cast<size_t>(source_->size() - data_base);
    const std::unique_ptr<ByteSource> in_memory =
        copy ? memory_source(data, size, source_->name()) : nullptr;
    // Offsets below are the source's; data holds source offsets [data_base, data_base + size).
    const ByteSource& held = copy ? *in_memory : *source_;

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

    std::atomic<bool> failed{false};
    // Each stage is one parallel run over the pieces, the threads taking pieces in turn: a run
    // never waits for a thread that may not come (run_parallel's rule), so stages that must see
    // all of the one before are separate runs.
    auto over_pieces = [&](const std::function<void(Piece&)>& stage) {
        std::atomic<int> next{0};
        run_parallel(options_.executor, threads, [&](int) {
            for (int j = next++; j < count && !failed; j = next++) {
                try {
                    stage(pieces[static_cast<size_t>(j)]);
                } catch (const std::bad_alloc&) {
                    failed = true;
                }
            }
        });
    };
    // Each piece is searched for markers that lie wholly inside it (its thread may be the first
    // to hold its bytes); those that straddle two pieces are looked for afterwards.
    over_pieces([&](Piece& p) {
        const auto from = static_cast<size_t>(p.from - data_base);
        const auto to = static_cast<size_t>(p.to - data_base);
        if (copy) {
            size_t read = 0;
            if (!source_->read_at(p.from, copy.get() + from, to - from, &read).ok() ||
                read != to - from) {
                failed = true;
                return;
            }
        }
        std::vector<int64_t> found;
        if (!find_markers(data, to, from, to, marker, most_candidates(p), &found)) failed = true;
        for (int64_t at : found) p.candidates.push_back({at + data_base, at + data_base + 4});
    });
    if (failed) return false;
    for (Piece& p : pieces) {
        const auto to = static_cast<size_t>(p.to - data_base);
        for (size_t at = to - std::min<size_t>(to, 3); at < to && at + 4 <= size; ++at)
            if (std::equal(marker.bytes, marker.bytes + 4, data + at))
                p.candidates.push_back({int64_t(at) + data_base, int64_t(at) + data_base + 4});
        p.kept[0] = static_cast<int64_t>(p.candidates.size());
    }
    int round = 0;
    for (; !failed && round < kComponents && surplus(pieces, round, end - begin) > 0; ++round) {
        over_pieces([&](Piece& p) {
            auto parses = [&](Candidate& c) {
                ByteCursor in(held, c.parsed_to - data_base);
                if (!skip_rle_component(in, length).ok()) return false;
                c.parsed_to = in.offset() + data_base;
                return true;
            };
            auto kept = std::stable_partition(p.candidates.begin(), p.candidates.end(), parses);
            p.candidates.erase(kept, p.candidates.end());
            p.kept[round + 1] = static_cast<int64_t>(p.candidates.size());
        });
    }
    if (failed || surplus(pieces, round, end - begin) != 0) return false;
    place_pieces(pieces, begin, end, source_->size());

    over_pieces([&](Piece& p) {
        if (p.first_row == p.row_limit) return;
        const Status s = reporting_exhaustion(source_->name(), length, [&] {
            FloatScanlineDecoder decoder(format_, length, options_.decode_mode, caching);
            p.ends.reserve(static_cast<size_t>(p.row_limit - p.first_row));
            ByteCursor in(held, p.start - data_base);
            for (int row = p.first_row; row < p.row_limit && in.offset() + data_base < p.limit;
                 ++row) {
                RADIANCE_TRY(decoder.decode(in, out + int64_t(row - begin) * row_stride));
                p.ends.push_back(in.offset() + data_base);
            }
            return Status{};
        });
        if (!s.ok()) failed = true;
    });
    if (failed || !pieces_agree(pieces, begin, end, first)) return false;

    // Keep what the pieces learnt about scanline starts for later reads.
    for (const Piece& p : pieces) record_offsets(p.first_row + 1, p.ends.data(), p.ends.size());
    return true;
}

Status PictureReader::Impl::decode_in_chunks(int begin, int end, float* out, int64_t row_stride,
                                             OutputCaching caching, int threads) {
    // Workers take chunks in order. A chunk's start comes from the offset index: the worker
    // scans (parses without converting) from the furthest known offset to it, so scanning
    // overlaps with the other workers' decoding instead of preceding it. Each worker reads
    // through one cursor, so a scan that ends at its chunk leaves the chunk's first bytes in the
    // cursor's buffer.
    const int total = end - begin;
    const int chunk = std::max(16, std::min(256, total / (threads * 8)));
    const int chunks = (total + chunk - 1) / chunk;
    std::atomic<int> next{0};
    std::atomic<bool> failed{false};
    std::vector<Status> results(static_cast<size_t>(threads));
    run_parallel(options_.executor, threads, [&](int t) {
        ByteCursor in(*source_, data_offset_);
        for (int c = next++; c < chunks && !failed; c = next++) {
            const int b = begin + c * chunk;
            const int e = std::min(end, b + chunk);
            Status s = index_through(b, in);
            if (s.ok()) {
                in.seek(scanline_offset(b));
                s = decode_range(in, b, e, out + int64_t(b - begin) * row_stride, row_stride,
                                 caching);
            }
            if (!s.ok()) {
                results[static_cast<size_t>(t)] = std::move(s);
                failed = true;
            }
        }
    });
    for (Status& s : results)
        if (!s.ok()) return s;
    return {};
}

}  // namespace radiance
