// SPDX-License-Identifier: Apache-2.0
#include "options.hpp"

#include <cstdlib>

namespace bench {

bool Options::parse(int argc, char** argv, int first, std::string* error) {
    for (int i = first; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) {
            *error = "unexpected argument " + arg;
            return false;
        }
        const bool has_value = i + 1 < argc && std::string(argv[i + 1]).compare(0, 2, "--") != 0;
        values_[arg.substr(2)] = has_value ? argv[++i] : "1";
    }
    return true;
}

std::string Options::text(const std::string& key, const std::string& fallback) const {
    const auto it = values_.find(key);
    return it == values_.end() ? fallback : it->second;
}

bool Options::integer(const std::string& key, int fallback, int* out, std::string* error) const {
    const auto it = values_.find(key);
    if (it == values_.end()) {
        *out = fallback;
        return true;
    }
    char* end = nullptr;
    const long v = std::strtol(it->second.c_str(), &end, 10);
    if (it->second.empty() || *end || v < -1000000000L || v > 1000000000L) {
        *error = "--" + key + " takes an integer, not " + it->second;
        return false;
    }
    *out = static_cast<int>(v);
    return true;
}

bool Options::real(const std::string& key, double fallback, double* out, std::string* error) const {
    const auto it = values_.find(key);
    if (it == values_.end()) {
        *out = fallback;
        return true;
    }
    char* end = nullptr;
    *out = std::strtod(it->second.c_str(), &end);
    if (it->second.empty() || *end) {
        *error = "--" + key + " takes a number, not " + it->second;
        return false;
    }
    return true;
}

}  // namespace bench
