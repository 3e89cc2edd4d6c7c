// SPDX-License-Identifier: Apache-2.0
// What a file holds: one of Radiance's kinds (picture, octree, ...), or, for a file that is not
// Radiance's, what it looks like (an OpenEXR image, a TIFF, an Analyze header named .hdr, a Git LFS
// pointer left where a picture was...), so that a reader's error can say "not a Radiance picture
// (it looks like an OpenEXR image)" instead of failing somewhere inside the other format's bytes.
//
// Radiance's kinds are told apart by the FORMAT= line of the information header; a header without
// one is told by what follows it (a resolution line: a picture, as Radiance assumes; an octree's
// magic number: an octree; NROWS= and NCOLS= and no resolution line: a text matrix, as rmtxop
// assumes). A file that starts with "#?" is Radiance's whatever follows; one
// without (Radiance reads those too) must also show a complete header followed by its kind's data.
// The FORMAT names and the octree magic number are defined here, once, for every reader and writer.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "radiance/byte_io.hpp"
#include "radiance/status.hpp"

namespace radiance {

// The FORMAT= values of Radiance's kinds, as Radiance 6.0a writes them.
constexpr const char* kRgbeFormat = "32-bit_rle_rgbe";
constexpr const char* kXyzeFormat = "32-bit_rle_xyze";
constexpr const char* kSpectralFormat = "Radiance_spectra";
// The name development builds of Radiance used for spectral pictures for a few days in 2023-11.
constexpr const char* kSpectralFormatDevelopment = "Radiance_rle_spectra";
constexpr const char* kOctreeFormat = "Radiance_octree";

// An octree stores, big-endian in the two bytes after its header, this plus the size in bytes of
// its object indices (sizeof(OBJECT) of the oconv that wrote it).
constexpr int kOctreeMagicBase = 283;
constexpr int kOctreeMaxObjectSize = 8;

enum class FileKind {
    Unknown,  // binary data of no kind listed here
    Empty,    // no bytes at all
    Text,     // printable text that is none of the kinds below
    // Radiance's own
    Picture,        // RGBE, XYZE or spectral picture
    Octree,         // octree, normal or frozen
    DepthMap,       // 16-bit encoded depth (.dpt)
    NormalMap,      // 32-bit encoded normals (.nrm)
    IdentifierMap,  // 8-, 16- or 24-bit indexed names (.idx)
    Matrix,         // ascii, float or double matrix (RGBE, XYZE and spectral ones are pictures)
    RadianceOther,  // a Radiance header whose FORMAT names no kind listed here
    // Other formats
    OpenExr,
    Tiff,
    Png,
    Jpeg,
    Gif,
    SoftimagePic,
    AnalyzeHeader,
    EnviHeader,
    GitLfsPointer,
};

struct FileIdentity {
    FileKind kind = FileKind::Unknown;
    std::string format;  // the FORMAT= value of a Radiance header; "" when there is none

    // One of Radiance's own kinds.
    bool is_radiance() const;
    // With its article: "a Radiance picture", "an OpenEXR image", "a Radiance file with
    // FORMAT=16-bit_encoded_depth".
    std::string description() const;
};

// How many bytes identification looks at for a file without "#?" (whose header must end within
// them); a "#?" header is read to its end, as a reader would.
constexpr size_t kIdentifyBytes = 8192;

// What `source` holds from `offset` on. Fails only when the source cannot be read; bytes of any
// kind give an identity.
Status identify(const ByteSource& source, FileIdentity* out, int64_t offset = 0);

// "a Radiance picture", "an OpenEXR image", ...
const char* describe_kind(FileKind kind);

// The kind a FORMAT= value names, if it names one of Radiance's kinds.
std::optional<FileKind> kind_of_format(const std::string& format);

// For a reader of `expected` that failed on `source`: when the bytes are positively another
// format's, a BadFormat failure at byte `offset` that says so ("not a Radiance picture (it looks
// like a PNG image)"); otherwise `failure` unchanged, as it says best what is wrong.
Status explain_failure(FileKind expected, const ByteSource& source, int64_t offset, Status failure);

}  // namespace radiance
