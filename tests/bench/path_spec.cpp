// SPDX-License-Identifier: Apache-2.0
#include "path_spec.hpp"

namespace bench {

bool parse_path_spec(const Options& options, PathSpec* out, std::string* error) {
    const std::string path = options.text("path");
    const std::string oiio_prefix = "oiio:";
    if (path == "lib") {
        out->library = true;
    } else if (path == "lib-no-offset") {
        out->library = true;
        out->decode_mode = radiance::DecodeMode::NoOffset;
    } else if (path.compare(0, oiio_prefix.size(), oiio_prefix) == 0 &&
               path.size() > oiio_prefix.size()) {
        out->oiio.format = path.substr(oiio_prefix.size());
        out->oiio.compression = options.text("compression");
        out->oiio.half = options.has("half");
    } else {
        *error = "--path takes lib, lib-no-offset or oiio:<format>, not \"" + path + "\"";
        return false;
    }
    return true;
}

}  // namespace bench
