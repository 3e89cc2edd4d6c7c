// SPDX-License-Identifier: Apache-2.0
#include "json_line.hpp"

#include <cmath>
#include <cstdio>

namespace bench {
namespace {

std::string quoted(const std::string& s) {
    std::string q = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\') {
            q += '\\';
            q += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char esc[8];
            std::snprintf(esc, sizeof esc, "\\u%04x", c);
            q += esc;
        } else {
            q += c;
        }
    }
    return q + "\"";
}

// JSON has no infinity or NaN; null stands for "not a number" and the driver reads it as such.
std::string number(double v) {
    if (!std::isfinite(v)) return "null";
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", v);
    return text;
}

}  // namespace

void JsonLine::key(const std::string& k) {
    if (!body_.empty()) body_ += ", ";
    body_ += quoted(k) + ": ";
}

JsonLine& JsonLine::add(const std::string& k, const std::string& value) {
    key(k);
    body_ += quoted(value);
    return *this;
}

JsonLine& JsonLine::add(const std::string& k, double value) {
    key(k);
    body_ += number(value);
    return *this;
}

JsonLine& JsonLine::add(const std::string& k, int64_t value) {
    key(k);
    body_ += std::to_string(value);
    return *this;
}

JsonLine& JsonLine::add(const std::string& k, bool value) {
    key(k);
    body_ += value ? "true" : "false";
    return *this;
}

JsonLine& JsonLine::add(const std::string& k, const std::vector<double>& values) {
    key(k);
    body_ += "[";
    for (size_t i = 0; i < values.size(); ++i) body_ += (i ? ", " : "") + number(values[i]);
    body_ += "]";
    return *this;
}

}  // namespace bench
