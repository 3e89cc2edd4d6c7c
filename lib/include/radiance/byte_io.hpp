// SPDX-License-Identifier: Apache-2.0
// Where bytes come from and go to: files, memory, or a caller's own stream (OpenImageIO's IOProxy).
//
// Sources are positional (read_at), so several threads can decode different scanlines at once and a
// reader can jump backwards without a seek state to protect. A source whose bytes already sit in
// memory (a caller's buffer) exposes them through contiguous(), which lets the decoders run
// straight over the bytes with no copy at all.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "radiance/status.hpp"

namespace radiance {

class ByteSource {
public:
    virtual ~ByteSource() = default;
    // Name used in error messages (usually the path).
    virtual const std::string& name() const = 0;
    // Total size in bytes, or -1 when the source cannot tell.
    virtual int64_t size() const = 0;
    // Read up to n bytes at offset into dst; *got receives the count (short only at the end of the
    // data). Must be safe to call from several threads at once.
    virtual Status read_at(int64_t offset, void* dst, size_t n, size_t* got) const = 0;
    // All bytes, if the source holds them in memory; nullptr otherwise.
    virtual const uint8_t* contiguous() const { return nullptr; }
};

class ByteSink {
public:
    virtual ~ByteSink() = default;
    virtual const std::string& name() const = 0;
    // Append n bytes. A failure is sticky: later writes fail too.
    virtual Status write(const void* src, size_t n) = 0;
    // Push everything out and report any deferred error (a full disk shows up here at the latest).
    virtual Status finish() = 0;
};

// A file, read with pread (never mapped, so a file truncated while open gives short reads, not a
// signal). Fails with a message naming the path.
Status open_file_source(const std::string& path, std::unique_ptr<ByteSource>* out);

// Bytes owned by the caller, which must outlive the source.
std::unique_ptr<ByteSource> memory_source(const void* data, size_t size, std::string name);

// Bytes owned by the source.
std::unique_ptr<ByteSource> owned_memory_source(std::vector<uint8_t> bytes, std::string name);

// Read a whole stream (a pipe, standard input) into memory, refusing more than max_bytes.
Status read_stream_source(int fd, std::string name, size_t max_bytes,
                          std::unique_ptr<ByteSource>* out);

// A source backed by a caller's positional read function (the OIIO plugin wraps IOProxy::pread).
using ReadAtFunction = std::function<Status(int64_t offset, void* dst, size_t n, size_t* got)>;
std::unique_ptr<ByteSource> callback_source(ReadAtFunction read_at, int64_t size, std::string name);

// A file opened for writing (created or truncated), with its own buffer.
Status open_file_sink(const std::string& path, std::unique_ptr<ByteSink>* out);

// A sink on an open file descriptor (standard output); the descriptor is not closed.
std::unique_ptr<ByteSink> fd_sink(int fd, std::string name);

// Appends to a caller's vector, which must outlive the sink.
std::unique_ptr<ByteSink> memory_sink(std::vector<uint8_t>* bytes, std::string name);

// A sink backed by a caller's write function (the OIIO plugin wraps IOProxy::write). The function
// returns the number of bytes it took; fewer than asked is an error.
using WriteFunction = std::function<size_t(const void* src, size_t n)>;
std::unique_ptr<ByteSink> callback_sink(WriteFunction write, std::string name);

}  // namespace radiance
