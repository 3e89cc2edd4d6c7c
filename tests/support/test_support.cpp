// SPDX-License-Identifier: Apache-2.0
#include "test_support.hpp"

#include <sys/stat.h>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <iterator>

namespace radiance::test {
namespace {

std::string lowercase_env(const char* name) {
    const char* value = std::getenv(name);
    std::string s = value ? value : "";
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

bool strict_mode() {
    const std::string setting = lowercase_env("RADIANCE_STRICT");
    if (!setting.empty())
        return setting != "0" && setting != "false" && setting != "no" && setting != "off";
    const std::string ci = lowercase_env("CI");
    return ci == "1" || ci == "true" || ci == "yes";
}

std::string shared_dir() {
    const char* env = std::getenv("RADIANCE_SHARED_DIR");
    return env && *env ? env : RADIANCE_SHARED_DIR;
}

std::string shared_path(const std::string& relative) { return shared_dir() + "/" + relative; }

std::vector<uint8_t> shared_bytes(const std::string& relative) {
    std::ifstream in(shared_path(relative), std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

bool shared_exists(const std::string& relative) {
    struct stat st {};
    return stat(shared_path(relative).c_str(), &st) == 0;
}

std::string missing_reference_message(const std::string& what) {
    return "missing reference (strict mode, CI/RADIANCE_STRICT): " + what;
}

}  // namespace radiance::test
