// SPDX-License-Identifier: Apache-2.0
#include "radiance/status.hpp"

namespace radiance {

const char* error_kind_name(ErrorKind kind) {
    switch (kind) {
        case ErrorKind::Io: return "I/O error";
        case ErrorKind::Truncated: return "truncated";
        case ErrorKind::BadHeader: return "bad header";
        case ErrorKind::BadResolution: return "bad resolution";
        case ErrorKind::BadFormat: return "bad format";
        case ErrorKind::BadScanline: return "bad scanline";
        case ErrorKind::TooLarge: return "too large";
        case ErrorKind::BadOctree: return "bad octree";
        case ErrorKind::BadScene: return "bad scene";
        case ErrorKind::Unsupported: return "unsupported";
        case ErrorKind::InvalidArgument: return "invalid argument";
    }
    return "error";
}

const Error& Status::error() const {
    static const Error none;
    return error_ ? *error_ : none;
}

std::string Error::describe() const {
    std::string where = source;
    auto add = [&where](const std::string& part) {
        where += where.empty() ? part : (where.back() == ':' ? " " : ", ") + part;
    };
    if (!where.empty()) where += ':';
    if (offset >= 0) add("byte " + std::to_string(offset));
    if (scanline >= 0) add("scanline " + std::to_string(scanline));
    if (node >= 0) add("node " + std::to_string(node));
    if (where.empty()) return message;
    if (where.back() == ':') return where + " " + message;
    return where + ": " + message;
}

}  // namespace radiance
