// SPDX-License-Identifier: Apache-2.0
// Errors as values: one error type for the whole library, carrying what failed and where.
//
// Every fallible call returns a Status (or fills one). A failed Status names the file (or stream),
// the byte offset where the problem was found, and the scanline or octree node when there is one,
// so a message alone is enough to locate the damage: "pic.hdr: byte 1234, scanline 7: RLE overrun".
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>

namespace radiance {

enum class ErrorKind {
    Io,               // the operating system or the byte source/sink failed
    Truncated,        // the data ended before the format said it would
    BadHeader,        // information header malformed or unusable
    BadResolution,    // resolution line malformed, or dimensions out of range
    BadFormat,        // FORMAT / NCOMP not a picture format this library handles
    BadScanline,      // scanline data inconsistent (RLE overrun, length mismatch)
    TooLarge,         // dimensions or counts that cannot fit the file or memory
    BadOctree,        // octree structure malformed
    BadScene,         // scene text malformed
    Unsupported,      // a valid request this library does not implement
    InvalidArgument,  // the caller asked for something impossible
};

// The kind's name as the messages print it ("I/O error", "truncated", ...); a static string.
const char* error_kind_name(ErrorKind kind);

// What a failed Status carries.
struct Error {
    ErrorKind kind = ErrorKind::Io;
    std::string message;    // what went wrong, without location
    std::string source;     // file or stream name; empty if unknown
    int64_t offset = -1;    // byte offset in the source; -1 if not applicable
    int64_t scanline = -1;  // file scanline index; -1 if not applicable
    int64_t node = -1;      // octree node or object index; -1 if not applicable

    // "source: byte N, scanline S: message" with the absent parts left out.
    std::string describe() const;
};

// The result of every fallible call: success, or an Error. [[nodiscard]]: ignoring one is a
// compile warning.
class [[nodiscard]] Status {
public:
    Status() = default;  // success
    // A failure with no location yet; the setters below add it on the way out.
    static Status failure(ErrorKind kind, std::string message) {
        Status s;
        s.error_ = std::make_unique<Error>();
        s.error_->kind = kind;
        s.error_->message = std::move(message);
        return s;
    }
    // A success is one null pointer, so the statuses every scanline passes up cost nothing to
    // return; only a failure carries its Error.
    Status(const Status& other)
        : error_(other.error_ ? std::make_unique<Error>(*other.error_) : nullptr) {}
    Status(Status&&) noexcept = default;
    Status& operator=(const Status& other) {
        if (this != &other)
            error_ = other.error_ ? std::make_unique<Error>(*other.error_) : nullptr;
        return *this;
    }
    Status& operator=(Status&&) noexcept = default;

    bool ok() const { return !error_; }
    explicit operator bool() const { return ok(); }  // true on success
    // The error of a failure; an empty Error for a success.
    const Error& error() const;
    // The error's describe(), or "ok".
    std::string describe() const { return error_ ? error_->describe() : std::string("ok"); }

    // Location setters fill in context as the error travels outward; each keeps an inner value
    // already set, because the innermost layer knows best where the damage is.
    Status& at_offset(int64_t offset) {
        if (error_ && error_->offset < 0) error_->offset = offset;
        return *this;
    }
    Status& in_scanline(int64_t scanline) {
        if (error_ && error_->scanline < 0) error_->scanline = scanline;
        return *this;
    }
    Status& at_node(int64_t node) {
        if (error_ && error_->node < 0) error_->node = node;
        return *this;
    }
    Status& in_source(const std::string& source) {
        if (error_ && error_->source.empty()) error_->source = source;
        return *this;
    }

private:
    std::unique_ptr<Error> error_;
};

// Propagate a failed Status to the caller.
#define RADIANCE_TRY(expr)                                 \
    do {                                                   \
        ::radiance::Status radiance_try_s_ = (expr);       \
        if (!radiance_try_s_.ok()) return radiance_try_s_; \
    } while (0)

}  // namespace radiance
