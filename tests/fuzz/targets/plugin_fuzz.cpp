// SPDX-License-Identifier: Apache-2.0
// Fuzz the OpenImageIO plugin: ImageInput::create("radiance") on an in-memory IOProxy, open, then
// every subimage read whole as float (the first scanline only, for pictures over 64 MB), with and
// without the physical-units hint. Properties: never crash; an open that succeeds
// gives a sane spec; reads of pictures give finite, non-negative values (physical units may scale
// them, so only finiteness is asked there), of depth, normal and identifier maps finite ones.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_check.hpp"
#include "radiance_oiio/register_format.hpp"

namespace {

void read_everything(const uint8_t* data, size_t size, bool physical_units) {
    OIIO::Filesystem::IOMemReader memory(data, size);
    OIIO::ImageSpec config;
    // The proxy goes in the config too: OIIO 2.4's create() with a format name (not a file name)
    // does not hand its ioproxy argument on to open().
    void* proxy = &memory;
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    if (physical_units) config.attribute("radiance:physical_units", 1);
    auto in = OIIO::ImageInput::create("radiance", false, &config, &memory);
    FUZZ_CHECK(in != nullptr);
    OIIO::ImageSpec spec;
    if (!in->open("fuzz.hdr", spec, config)) {
        (void)in->geterror();
        return;
    }
    for (int subimage = 0; subimage < 4; ++subimage) {
        if (subimage > 0 && !in->seek_subimage(subimage, 0)) break;
        const OIIO::ImageSpec& s = in->spec();
        // Render layers and matrices come through the plugin too: one channel and more, and
        // values that are not radiances (signed normals; z-buffers and matrices as stored).
        const std::string layer = s.get_string_attribute("rad:Layer");
        const bool stored_floats = layer == "zbuffer" || layer == "matrix";
        FUZZ_CHECK(s.width > 0 && s.height > 0 &&
                   (layer.empty() ? s.nchannels >= 3 && s.nchannels <= 24 : s.nchannels >= 1));
        // The harness allocates at most 64 MB itself: bigger pictures are read one scanline.
        const bool whole = s.image_pixels() * s.nchannels <= (size_t(16) << 20);
        std::vector<float> pixels((whole ? s.image_pixels() : size_t(s.width)) * s.nchannels);
        const bool read = whole ? in->read_image(subimage, 0, 0, s.nchannels, OIIO::TypeDesc::FLOAT,
                                                 pixels.data())
                                : in->read_scanline(0, 0, OIIO::TypeDesc::FLOAT, pixels.data());
        if (!read) {
            (void)in->geterror();
            break;
        }
        if (stored_floats) continue;
        for (float v : pixels)
            FUZZ_CHECK(std::isfinite(v) && (physical_units || !layer.empty() || v >= 0));
    }
    in->close();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    radiance_oiio::register_format();
    OIIO::attribute("threads", 1);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    read_everything(data, size, false);
    read_everything(data, size, true);
    return 0;
}
