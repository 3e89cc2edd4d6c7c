// SPDX-License-Identifier: Apache-2.0
// Says so on stderr when radiance.imageio.so is loaded into a process whose OpenImageIO is
// another minor version than the one it was built for. OIIO closes such a plugin without a word
// (its plugin ABI number differs), so otherwise the user only sees the format missing.
//
// The check reads /proc/self/maps rather than asking OIIO: the plugin's own calls into OIIO
// reach the OIIO it was linked with, which is loaded beside the host's in exactly this case.
#include <OpenImageIO/oiioversion.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

// "libOpenImageIO.so.MAJOR.MINOR..." in a line of /proc/self/maps, as major * 100 + minor.
int oiio_version_in(const char* line) {
    const char* at = std::strstr(line, "/libOpenImageIO.so.");
    if (!at) return -1;
    char* end = nullptr;
    const long major = std::strtol(at + std::strlen("/libOpenImageIO.so."), &end, 10);
    if (*end != '.') return -1;
    const long minor = std::strtol(end + 1, nullptr, 10);
    return static_cast<int>(major * 100 + minor);
}

__attribute__((constructor)) void warn_about_another_oiio() {
    FILE* maps = std::fopen("/proc/self/maps", "r");
    if (!maps) return;
    constexpr int kBuiltFor = OIIO_VERSION_MAJOR * 100 + OIIO_VERSION_MINOR;
    int other = -1;
    char line[4096];
    while (other < 0 && std::fgets(line, sizeof line, maps)) {
        const int version = oiio_version_in(line);
        if (version >= 0 && version != kBuiltFor) other = version;
    }
    std::fclose(maps);
    if (other >= 0)
        std::fprintf(stderr,
                     "radiance.imageio.so: built for OpenImageIO %d.%d (plugin ABI %d), but this "
                     "process runs OpenImageIO %d.%d, which ignores it: use the radiance-oiio "
                     "built for %d.%d\n",
                     OIIO_VERSION_MAJOR, OIIO_VERSION_MINOR, OIIO_PLUGIN_VERSION, other / 100,
                     other % 100, other / 100, other % 100);
}

}  // namespace
