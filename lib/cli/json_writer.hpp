// SPDX-License-Identifier: Apache-2.0
// A small streaming JSON writer for the CLI's --json output.
#pragma once

#include <string>
#include <vector>

namespace radiance::cli {

class JsonWriter {
public:
    // Objects and arrays nest; keys are given for members of objects.
    JsonWriter& begin_object(const char* key = nullptr);
    JsonWriter& end_object();
    JsonWriter& begin_array(const char* key = nullptr);
    JsonWriter& end_array();
    JsonWriter& value(const char* key, const std::string& v);
    JsonWriter& value(const char* key, const char* v) { return value(key, std::string(v)); }
    JsonWriter& value(const char* key, double v);
    JsonWriter& value(const char* key, long long v);
    JsonWriter& value(const char* key, int v) { return value(key, static_cast<long long>(v)); }
    JsonWriter& value(const char* key, bool v);
    JsonWriter& null(const char* key);
    JsonWriter& numbers(const char* key, const double* v, size_t n);

    const std::string& text() const { return out_; }

private:
    void key(const char* k);
    std::string out_;
    std::vector<bool> first_;  // per open container: no member written yet
};

// The string as a JSON literal, quotes included; bytes that are not valid UTF-8 become U+FFFD.
std::string json_quote(const std::string& s);

}  // namespace radiance::cli
