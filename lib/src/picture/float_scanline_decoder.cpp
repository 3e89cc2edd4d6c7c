// SPDX-License-Identifier: Apache-2.0
#include "float_scanline_decoder.hpp"

#include "radiance/scanline_codec.hpp"

namespace radiance {

FloatScanlineDecoder::FloatScanlineDecoder(const PixelFormat& format, int length, DecodeMode mode,
                                           OutputCaching caching)
    : format_(format), length_(length), mode_(mode), caching_(caching) {
    const size_t n = static_cast<size_t>(length);
    plane_stride_ = n + kPlaneSlack;
    scratch_.resize(format.model == ColourModel::Spectral
                        ? n * static_cast<size_t>(format.bytes_per_pixel())
                        : plane_stride_ * 4);
}

Status FloatScanlineDecoder::decode(ByteCursor& in, float* row) {
    const size_t n = static_cast<size_t>(length_);
    if (format_.model == ColourModel::Spectral) {
        RADIANCE_TRY(decode_scanline_flat(in, length_, format_.bytes_per_pixel(), scratch_.data()));
        decode_pixels(scratch_.data(), n, format_.channels, row, mode_);
        return {};
    }
    bool planar = false;
    RADIANCE_TRY(decode_scanline4_planes(in, length_, scratch_.data(), plane_stride_, &planar));
    if (planar) decode_planes(scratch_.data(), plane_stride_, n, row, mode_, caching_);
    else decode_pixels(scratch_.data(), n, 3, row, mode_);
    return {};
}

}  // namespace radiance
