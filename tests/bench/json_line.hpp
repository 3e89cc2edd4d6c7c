// SPDX-License-Identifier: Apache-2.0
// One flat JSON object on one line: what each benchmark run reports to the driver script.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bench {

class JsonLine {
public:
    JsonLine& add(const std::string& key, const std::string& value);
    JsonLine& add(const std::string& key, const char* value) {
        return add(key, std::string(value));
    }
    JsonLine& add(const std::string& key, double value);
    JsonLine& add(const std::string& key, int64_t value);
    JsonLine& add(const std::string& key, int value) {
        return add(key, static_cast<int64_t>(value));
    }
    JsonLine& add(const std::string& key, bool value);
    JsonLine& add(const std::string& key, const std::vector<double>& values);
    std::string str() const { return "{" + body_ + "}"; }

private:
    void key(const std::string& k);
    std::string body_;
};

}  // namespace bench
