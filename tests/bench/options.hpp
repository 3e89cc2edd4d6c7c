// SPDX-License-Identifier: Apache-2.0
// Command-line options of the form --key value (or a bare --flag), read by name.
#pragma once

#include <map>
#include <string>

namespace bench {

class Options {
public:
    // Parse argv[first..argc). Fails on a stray positional argument.
    bool parse(int argc, char** argv, int first, std::string* error);
    bool has(const std::string& key) const { return values_.count(key) != 0; }
    std::string text(const std::string& key, const std::string& fallback = "") const;
    // Numbers fail (return false, fill *error) when present but malformed.
    bool integer(const std::string& key, int fallback, int* out, std::string* error) const;
    bool real(const std::string& key, double fallback, double* out, std::string* error) const;

private:
    std::map<std::string, std::string> values_;
};

}  // namespace bench
