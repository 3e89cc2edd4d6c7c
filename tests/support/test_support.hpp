// SPDX-License-Identifier: Apache-2.0
// What the GoogleTest tests share: where the shared folder is, and what to do when a reference a
// test compares against is not there.
//
// Strictness, the same rule as tests/check_support.py: a missing reference skips the test, except
// in strict mode (RADIANCE_STRICT=1, or CI=true while RADIANCE_STRICT is unset), where it fails.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace radiance::test {

// True when a missing reference must fail the test.
bool strict_mode();

// The shared folder: $RADIANCE_SHARED_DIR, else the one the build was configured with.
std::string shared_dir();
// shared_dir() + "/" + relative.
std::string shared_path(const std::string& relative);
// The bytes of a file under the shared folder; empty when it cannot be read.
std::vector<uint8_t> shared_bytes(const std::string& relative);
// Whether a file or folder under the shared folder exists.
bool shared_exists(const std::string& relative);

// The message a strict run fails with.
std::string missing_reference_message(const std::string& what);

}  // namespace radiance::test

// In a GoogleTest test body: when `present` is false, skip the test with `what` as the reason, or,
// in strict mode, fail it. `what` is anything a std::string can be built from.
#define RADIANCE_REQUIRE_REFERENCE(present, what)                                         \
    do {                                                                                  \
        if (!(present)) {                                                                 \
            if (::radiance::test::strict_mode())                                          \
                FAIL() << ::radiance::test::missing_reference_message(std::string(what)); \
            GTEST_SKIP() << std::string(what);                                            \
        }                                                                                 \
    } while (0)
