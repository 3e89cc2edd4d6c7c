// SPDX-License-Identifier: Apache-2.0
#include "json_writer.hpp"

#include <cmath>
#include <cstdio>

namespace radiance::cli {

std::string json_quote(const std::string& s) {
    std::string out = "\"";
    for (size_t i = 0; i < s.size(); ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += static_cast<char>(c);
        } else if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else if (c < 0x80) {
            out += static_cast<char>(c);
        } else {
            // Copy a well-formed UTF-8 sequence; replace anything else.
            const int len = c >= 0xf0 && c < 0xf5 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 ? 2 : 0;
            bool ok = len > 0 && i + static_cast<size_t>(len) <= s.size();
            for (int k = 1; ok && k < len; ++k)
                ok = (static_cast<unsigned char>(s[i + static_cast<size_t>(k)]) & 0xc0) == 0x80;
            if (ok) {
                out.append(s, i, static_cast<size_t>(len));
                i += static_cast<size_t>(len) - 1;
            } else {
                out += "\xef\xbf\xbd";
            }
        }
    }
    return out + "\"";
}

void JsonWriter::key(const char* k) {
    if (!first_.empty()) {
        if (!first_.back()) out_ += ',';
        first_.back() = false;
    }
    if (k) out_ += json_quote(k) + ':';
}

JsonWriter& JsonWriter::begin_object(const char* k) {
    key(k);
    out_ += '{';
    first_.push_back(true);
    return *this;
}

JsonWriter& JsonWriter::end_object() {
    out_ += '}';
    first_.pop_back();
    return *this;
}

JsonWriter& JsonWriter::begin_array(const char* k) {
    key(k);
    out_ += '[';
    first_.push_back(true);
    return *this;
}

JsonWriter& JsonWriter::end_array() {
    out_ += ']';
    first_.pop_back();
    return *this;
}

JsonWriter& JsonWriter::value(const char* k, const std::string& v) {
    key(k);
    out_ += json_quote(v);
    return *this;
}

JsonWriter& JsonWriter::value(const char* k, double v) {
    key(k);
    if (!std::isfinite(v)) {
        out_ += "null";  // JSON has no NaN or infinity
        return *this;
    }
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    out_ += buf;
    return *this;
}

JsonWriter& JsonWriter::value(const char* k, long long v) {
    key(k);
    out_ += std::to_string(v);
    return *this;
}

JsonWriter& JsonWriter::value(const char* k, bool v) {
    key(k);
    out_ += v ? "true" : "false";
    return *this;
}

JsonWriter& JsonWriter::null(const char* k) {
    key(k);
    out_ += "null";
    return *this;
}

JsonWriter& JsonWriter::numbers(const char* k, const double* v, size_t n) {
    begin_array(k);
    for (size_t i = 0; i < n; ++i) value(nullptr, v[i]);
    return end_array();
}

}  // namespace radiance::cli
