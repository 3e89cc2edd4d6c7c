// SPDX-License-Identifier: Apache-2.0
#include "radiance/version.hpp"

namespace radiance {

const char* version() noexcept { return RADIANCE_VERSION_STRING; }

}  // namespace radiance
