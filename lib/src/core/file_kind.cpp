// SPDX-License-Identifier: Apache-2.0
#include "radiance/file_kind.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <vector>

#include "radiance/info_header.hpp"
#include "radiance/resolution.hpp"

namespace radiance {
namespace {

// ---- how a kind's data shows right after its header ----

bool resolution_line_follows(const uint8_t* data, size_t size) {
    const size_t n = std::min(size, static_cast<size_t>(kMaxResolutionLine));
    const void* nl = std::memchr(data, '\n', n);
    if (!nl) return false;
    const std::string line(reinterpret_cast<const char*>(data),
                           static_cast<size_t>(static_cast<const uint8_t*>(nl) - data));
    Resolution resolution;
    return parse_resolution(line, &resolution).ok();
}

bool octree_magic_follows(const uint8_t* data, size_t size) {
    if (size < 2) return false;
    const int object_size = (data[0] << 8 | data[1]) - kOctreeMagicBase;
    return object_size >= 1 && object_size <= kOctreeMaxObjectSize;
}

// A matrix's numbers (text or binary) have no signature: a header naming its FORMAT is enough.
bool any_data_follows(const uint8_t*, size_t) { return true; }

// ---- Radiance's kinds: one row each ----

struct RadianceKindRule {
    FileKind kind;
    const char* description;
    std::array<const char*, 4> formats;  // the FORMAT= values naming the kind (the rest nullptr)
    // Whether the kind's data starts at `data`, right after the header.
    bool (*data_follows)(const uint8_t* data, size_t size);
    // Whether a header without FORMAT may be this kind (Radiance assumes a picture; octrees
    // written before FORMAT lines existed show their magic number).
    bool without_format;
};

const RadianceKindRule kRadianceKinds[] = {
    {FileKind::Picture,
     "a Radiance picture",
     {kRgbeFormat, kXyzeFormat, kSpectralFormat, kSpectralFormatDevelopment},
     resolution_line_follows,
     true},
    {FileKind::Octree, "a Radiance octree", {kOctreeFormat}, octree_magic_follows, true},
    {FileKind::DepthMap,
     "a Radiance depth map",
     {"16-bit_encoded_depth"},
     resolution_line_follows,
     false},
    {FileKind::NormalMap,
     "a Radiance normal map",
     {"32-bit_encoded_normal"},
     resolution_line_follows,
     false},
    {FileKind::IdentifierMap,
     "a Radiance identifier map",
     {"8-bit_indexed_name", "16-bit_indexed_name", "24-bit_indexed_name"},
     resolution_line_follows,
     false},
    // RGBE, XYZE and spectral matrices are pictures, and read as pictures.
    {FileKind::Matrix, "a Radiance matrix", {"ascii", "float", "double"}, any_data_follows, false},
};

// What Radiance assumes of a header without FORMAT whose data shows no kind.
const RadianceKindRule& kAssumedKind = kRadianceKinds[0];

const RadianceKindRule& rule_of(FileKind kind) {
    for (const RadianceKindRule& rule : kRadianceKinds)
        if (rule.kind == kind) return rule;
    return kAssumedKind;
}

const RadianceKindRule* rule_for_format(const std::string& format) {
    for (const RadianceKindRule& rule : kRadianceKinds)
        for (const char* name : rule.formats)
            if (name && format == name) return &rule;
    return nullptr;
}

// The kind of a header without FORMAT, from what follows it; nullptr when nothing matches.
const RadianceKindRule* rule_for_data(const uint8_t* data, size_t size) {
    for (const RadianceKindRule& rule : kRadianceKinds)
        if (rule.without_format && rule.data_follows(data, size)) return &rule;
    return nullptr;
}

// ---- other formats, by their signatures ----

bool starts_with(const uint8_t* data, size_t size, const char* magic, size_t length) {
    return size >= length && std::memcmp(data, magic, length) == 0;
}

bool is_openexr(const uint8_t* d, size_t n) { return starts_with(d, n, "\x76\x2f\x31\x01", 4); }
bool is_tiff(const uint8_t* d, size_t n) {  // classic and BigTIFF, both byte orders
    return starts_with(d, n, "II*\0", 4) || starts_with(d, n, "MM\0*", 4) ||
           starts_with(d, n, "II+\0", 4) || starts_with(d, n, "MM\0+", 4);
}
bool is_png(const uint8_t* d, size_t n) { return starts_with(d, n, "\x89PNG\r\n\x1a\n", 8); }
bool is_jpeg(const uint8_t* d, size_t n) { return starts_with(d, n, "\xff\xd8\xff", 3); }
bool is_gif(const uint8_t* d, size_t n) {
    return starts_with(d, n, "GIF87a", 6) || starts_with(d, n, "GIF89a", 6);
}
bool is_softimage_pic(const uint8_t* d, size_t n) {
    return starts_with(d, n, "\x53\x80\xf6\x34", 4);
}
// Analyze 7.5 (and NIfTI-1) headers begin with their own size, 348, as a 32-bit integer in either
// byte order.
bool is_analyze(const uint8_t* d, size_t n) {
    return starts_with(d, n, "\0\0\x01\x5c", 4) || starts_with(d, n, "\x5c\x01\0\0", 4);
}
bool is_envi(const uint8_t* d, size_t n) {
    return starts_with(d, n, "ENVI\n", 5) || starts_with(d, n, "ENVI\r\n", 6);
}
bool is_git_lfs_pointer(const uint8_t* d, size_t n) {
    const char magic[] = "version https://git-lfs.github.com/spec/";
    return starts_with(d, n, magic, sizeof magic - 1);
}

struct ForeignKindRule {
    FileKind kind;
    const char* description;
    bool (*matches)(const uint8_t* data, size_t size);
};

const ForeignKindRule kForeignKinds[] = {
    {FileKind::OpenExr, "an OpenEXR image", is_openexr},
    {FileKind::Tiff, "a TIFF image", is_tiff},
    {FileKind::Png, "a PNG image", is_png},
    {FileKind::Jpeg, "a JPEG image", is_jpeg},
    {FileKind::Gif, "a GIF image", is_gif},
    {FileKind::SoftimagePic, "a Softimage PIC image", is_softimage_pic},
    {FileKind::AnalyzeHeader, "an Analyze 7.5 or NIfTI medical image header", is_analyze},
    {FileKind::EnviHeader, "an ENVI remote-sensing header", is_envi},
    {FileKind::GitLfsPointer, "a Git LFS pointer, not the file it stands for", is_git_lfs_pointer},
};

bool is_text(const uint8_t* d, size_t n) {
    for (size_t i = 0; i < n; ++i)
        if (d[i] < 0x20 && d[i] != '\n' && d[i] != '\r' && d[i] != '\t') return false;
    return true;
}

// The FORMAT= value of a header that has no end (cut short, or too long to read), from its complete
// lines within the prefix, read as the header reader reads them; "" when there is none.
std::string format_in_prefix(const std::vector<uint8_t>& prefix) {
    InfoHeader lines;
    size_t start = 0;
    for (size_t i = 0; i < prefix.size(); ++i) {
        if (prefix[i] != '\n') continue;
        lines.add_line(
            std::string(reinterpret_cast<const char*>(prefix.data()) + start, i - start));
        start = i + 1;
    }
    return lines.format();
}

FileIdentity radiance_identity(const std::string& format, const RadianceKindRule* rule) {
    FileIdentity id;
    id.format = format;
    id.kind = rule ? rule->kind : FileKind::RadianceOther;
    return id;
}

// A file that starts with "#?": Radiance's, whatever follows.
Status identify_marked(const ByteSource& source, int64_t offset, const std::vector<uint8_t>& prefix,
                       FileIdentity* out) {
    InfoHeader header;
    int64_t end = 0;
    if (!read_header_for_kind(source, offset, &header, &end).ok()) {
        const std::string format = format_in_prefix(prefix);
        *out = format.empty() ? radiance_identity("", &kAssumedKind)
                              : radiance_identity(format, rule_for_format(format));
        return {};
    }
    if (header.has_format()) {
        *out = radiance_identity(header.format(), rule_for_format(header.format()));
        return {};
    }
    uint8_t data[kMaxResolutionLine];
    size_t got = 0;
    RADIANCE_TRY(source.read_at(end, data, sizeof data, &got));
    const RadianceKindRule* rule = rule_for_data(data, got);
    // rmtxop reads a header without FORMAT as a text matrix; one giving its size is one.
    if (!rule && header.nrows() && header.ncols()) rule = &rule_of(FileKind::Matrix);
    *out = radiance_identity("", rule ? rule : &kAssumedKind);
    return {};
}

// A file without "#?" is Radiance's only when a whole header ends within the prefix and its kind's
// data follows.
bool identify_unmarked(const std::vector<uint8_t>& prefix, FileIdentity* out) {
    auto header_source = memory_source(prefix.data(), prefix.size(), "");
    InfoHeader header;
    int64_t end = 0;
    if (!read_header_for_kind(*header_source, 0, &header, &end).ok()) return false;
    const uint8_t* data = prefix.data() + end;
    const size_t size = prefix.size() - static_cast<size_t>(end);
    const RadianceKindRule* rule =
        header.has_format() ? rule_for_format(header.format()) : rule_for_data(data, size);
    if (!rule || !rule->data_follows(data, size)) return false;
    *out = radiance_identity(header.format(), rule);
    return true;
}

}  // namespace

bool FileIdentity::is_radiance() const {
    if (kind == FileKind::RadianceOther) return true;
    for (const RadianceKindRule& rule : kRadianceKinds)
        if (rule.kind == kind) return true;
    return false;
}

std::string FileIdentity::description() const {
    if (kind == FileKind::RadianceOther) return "a Radiance file with FORMAT=" + format;
    return describe_kind(kind);
}

const char* describe_kind(FileKind kind) {
    for (const RadianceKindRule& rule : kRadianceKinds)
        if (rule.kind == kind) return rule.description;
    for (const ForeignKindRule& rule : kForeignKinds)
        if (rule.kind == kind) return rule.description;
    switch (kind) {
        case FileKind::Empty: return "an empty file";
        case FileKind::Text: return "a text file";
        case FileKind::RadianceOther: return "a Radiance file of a kind this library does not read";
        default: return "a binary file of no kind listed here";
    }
}

std::optional<FileKind> kind_of_format(const std::string& format) {
    if (const RadianceKindRule* rule = rule_for_format(format)) return rule->kind;
    return std::nullopt;
}

Status identify(const ByteSource& source, FileIdentity* out, int64_t offset) {
    std::vector<uint8_t> prefix(kIdentifyBytes);
    size_t got = 0;
    RADIANCE_TRY(
        source.read_at(offset, prefix.data(), prefix.size(), &got).in_source(source.name()));
    prefix.resize(got);
    *out = FileIdentity();
    if (prefix.empty()) {
        out->kind = FileKind::Empty;
        return {};
    }
    if (starts_with(prefix.data(), prefix.size(), "#?", 2))
        return identify_marked(source, offset, prefix, out).in_source(source.name());
    if (identify_unmarked(prefix, out)) return {};
    for (const ForeignKindRule& rule : kForeignKinds) {
        if (rule.matches(prefix.data(), prefix.size())) {
            out->kind = rule.kind;
            return {};
        }
    }
    out->kind = is_text(prefix.data(), prefix.size()) ? FileKind::Text : FileKind::Unknown;
    return {};
}

Status explain_failure(FileKind expected, const ByteSource& source, int64_t offset,
                       Status failure) {
    FileIdentity found;
    if (failure.ok() || !identify(source, &found, offset).ok() || found.kind == expected ||
        found.is_radiance())
        return failure;
    switch (found.kind) {
        case FileKind::Unknown:
        case FileKind::Empty:
        case FileKind::Text: return failure;  // nothing positive to say: the reader's error is best
        default: break;
    }
    return Status::failure(ErrorKind::BadFormat, std::string("not ") + describe_kind(expected) +
                                                     " (it looks like " + found.description() + ")")
        .in_source(source.name())
        .at_offset(offset);
}

}  // namespace radiance
