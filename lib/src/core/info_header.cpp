// SPDX-License-Identifier: Apache-2.0
#include "radiance/info_header.hpp"

#include <locale.h>
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "header_variables.hpp"

namespace radiance {

// ---- chromaticities ----

std::optional<std::string> degenerate_chromaticities(const Chromaticities& c) {
    for (double v : c)
        if (!std::isfinite(v)) return std::string("a coordinate is not finite");
    if (std::all_of(c.begin(), c.end(), [](double v) { return v == 0; }))
        return std::string("all eight are zero (Photoshop's \"unspecified\")");
    if (!(c[7] > 0)) return std::string("the white has y <= 0");
    // Twice the signed area of the triangle (a, b, w) in the xy plane.
    const auto area = [](double ax, double ay, double bx, double by, double wx, double wy) {
        return (bx - ax) * (wy - ay) - (by - ay) * (wx - ax);
    };
    const double whole = area(c[0], c[1], c[2], c[3], c[4], c[5]);
    // Real gamuts span areas of 0.01 and more; 1e-9 only catches lines (and rounding of them).
    constexpr double kFlat = 1e-9;
    if (std::abs(whole) < kFlat) return std::string("the three primaries lie on one line");
    // The white's barycentric coordinates are how much of each primary white holds.
    const double share[3] = {area(c[2], c[3], c[4], c[5], c[6], c[7]) / whole,
                             area(c[4], c[5], c[0], c[1], c[6], c[7]) / whole,
                             area(c[0], c[1], c[2], c[3], c[6], c[7]) / whole};
    for (double s : share)
        if (std::abs(s) < kFlat)
            return std::string("the white lies on the line through two primaries");
    return std::nullopt;
}

// ---- lines and derived values ----

const std::string& InfoHeader::format() const { return format_ ? *format_ : empty_; }

void InfoHeader::set_format(std::string format) {
    const size_t b = format.find_first_not_of(" \t\r");
    if (b == std::string::npos) {
        format_.reset();
        return;
    }
    format.erase(format.find_last_not_of(" \t\r") + 1);
    format_ = format.substr(b);
}

void InfoHeader::add_line(std::string line, int64_t offset) {
    std::string value;
    const HeaderVariable* var = HeaderVariableTable::find(line, &value);
    if (var && std::strcmp(var->name, "FORMAT") == 0) {
        // Radiance's reader takes FORMAT out of the history; the last one wins.
        var->apply(*this, value);
        format_offset_ = offset;
        return;
    }
    HeaderVariableTable::apply(*this, line, var, value);
    lines_.push_back(std::move(line));
    line_offsets_.push_back(offset);
}

int64_t InfoHeader::variable_offset(const std::string& name) const {
    const std::string prefix = name + "=";
    for (size_t i = lines_.size(); i-- > 0;)
        if (lines_[i].compare(0, prefix.size(), prefix) == 0) return line_offsets_[i];
    return -1;
}

void InfoHeader::add_warning(std::string warning) {
    warnings_.insert(warnings_.begin() + static_cast<std::ptrdiff_t>(added_warnings_),
                     std::move(warning));
    ++added_warnings_;
}

void InfoHeader::derive(const std::string& line) { HeaderVariableTable::apply(*this, line); }

void InfoHeader::rederive() {
    InfoHeader fresh;
    fresh.id_line_ = id_line_;
    fresh.format_ = format_;
    // The reader's own warnings stay; the lines' are derived again from the lines that remain.
    fresh.warnings_.assign(warnings_.begin(),
                           warnings_.begin() + static_cast<std::ptrdiff_t>(added_warnings_));
    fresh.added_warnings_ = added_warnings_;
    for (const std::string& line : lines_) fresh.derive(line);
    fresh.lines_ = std::move(lines_);
    fresh.line_offsets_ = std::move(line_offsets_);
    *this = std::move(fresh);
}

void InfoHeader::remove_variable(const std::string& name) {
    if (name == "FORMAT") {
        format_.reset();
        return;
    }
    const std::string prefix = name + "=";
    size_t kept = 0;
    for (size_t i = 0; i < lines_.size(); ++i)
        if (lines_[i].compare(0, prefix.size(), prefix) != 0) {
            if (kept != i) lines_[kept] = std::move(lines_[i]);
            line_offsets_[kept++] = line_offsets_[i];
        }
    lines_.resize(kept);
    line_offsets_.resize(kept);
    rederive();
}

std::vector<std::string> InfoHeader::history() const {
    std::vector<std::string> out;
    std::string value;
    for (const std::string& line : lines_)
        if (!HeaderVariableTable::find(line, &value)) out.push_back(line);
    return out;
}

// ---- writing variables ----

namespace {

// The "C" locale, for numbers read and written the same whatever locale the host process set
// (a comma-decimal one would otherwise write EXPOSURE=0,5, which Radiance reads as 0).
locale_t c_numeric_locale() {
    static const locale_t c_locale = newlocale(LC_ALL_MASK, "C", nullptr);
    return c_locale;
}

}  // namespace

std::string format_number(const char* printf_format, double value) {
    char buf[128];
    const locale_t c_locale = c_numeric_locale();
    const locale_t previous = c_locale ? uselocale(c_locale) : nullptr;  // this thread only
    std::snprintf(buf, sizeof buf, printf_format, value);
    if (previous) uselocale(previous);
    return buf;
}

namespace {

// strtod or strtof itself, in a "C" locale of our own, over a NUL-terminated copy of the word (the
// bytes may be a mapped file with no NUL after them).
template <class Number, class Convert>
bool parse_c_number(const char* begin, const char* end, Number* out, const char** stop,
                    Convert convert) {
    const locale_t c_locale = c_numeric_locale();
    auto blank = [](char c) { return c == ' ' || (c >= '\t' && c <= '\r'); };
    *stop = begin;
    const char* p = begin;
    while (p < end && blank(*p)) ++p;
    const char* word_end = p;
    while (word_end < end && !blank(*word_end)) ++word_end;
    char word[512];
    const size_t n = static_cast<size_t>(word_end - p);
    if (n == 0 || n >= sizeof word || !c_locale) return false;  // no number, or an absurd one
    std::memcpy(word, p, n);
    word[n] = '\0';
    char* used = nullptr;
    const Number value = convert(word, &used, c_locale);
    if (used == word) return false;
    *out = value;
    *stop = p + (used - word);
    return true;
}

}  // namespace

bool parse_number(const char* begin, const char* end, double* out, const char** stop) {
    return parse_c_number(begin, end, out, stop, strtod_l);
}

bool parse_number(const char* begin, const char* end, float* out, const char** stop) {
    return parse_c_number(begin, end, out, stop, strtof_l);
}

void InfoHeader::add_exposure(double value) {
    add_line("EXPOSURE=" + format_number("%.4e", value));
}

void InfoHeader::add_colorcorr(const std::array<double, 3>& cc) {
    add_line("COLORCORR= " + format_number("%f", cc[0]) + " " + format_number("%f", cc[1]) + " " +
             format_number("%f", cc[2]));
}

void InfoHeader::add_pixaspect(double value) {
    add_line("PIXASPECT=" + format_number("%f", value));
}

void InfoHeader::add_primaries(const Chromaticities& p) {
    std::string line = "PRIMARIES=";
    for (double v : p) line += " " + format_number("%.4f", v);
    add_line(line);
}

void InfoHeader::add_view(const View& view) { add_line("VIEW= " + view.to_options()); }

void InfoHeader::add_software(const std::string& software) { add_line("SOFTWARE= " + software); }

void InfoHeader::add_capdate(const CalendarTime& t) { add_line("CAPDATE= " + t.to_string()); }

void InfoHeader::add_gmt(const CalendarTime& t) { add_line("GMT= " + t.to_string()); }

void InfoHeader::add_latlong(const LatLong& ll) {
    add_line("LATLONG= " + format_number("%.6f", ll.latitude) + " " +
             format_number("%.6f", ll.longitude));
}

void InfoHeader::add_frame(int frame) { add_line("FRAME=" + std::to_string(frame)); }

void InfoHeader::add_ncomp(int ncomp) { add_line("NCOMP=" + std::to_string(ncomp)); }

void InfoHeader::add_nrows(int nrows) { add_line("NROWS=" + std::to_string(nrows)); }

void InfoHeader::add_ncols(int ncols) { add_line("NCOLS=" + std::to_string(ncols)); }

void InfoHeader::add_big_endian(bool big_endian) {
    add_line(std::string("BigEndian=") + (big_endian ? "1" : "0"));
}

void InfoHeader::add_wavelength_splits(const std::array<double, 4>& wl) {
    std::string line = "WAVELENGTH_SPLITS=";
    for (double v : wl) line += " " + format_number("%g", v);
    add_line(line);
}

int format_line_padding(const std::string& format, int64_t offset) {
    auto starts = [&](const char* prefix) {
        return format.compare(0, std::strlen(prefix), prefix) == 0;
    };
    // Pictures ("32-bit_rle_" + three letters + "e") are never aligned.
    const bool picture = format.size() == 15 && starts("32-bit_rle_") && format.back() == 'e';
    const int align = picture            ? 0
                      : starts("float")  ? 4
                      : starts("double") ? 8
                      : starts("16-bit") ? 2
                      : starts("32-bit") ? 4
                      : starts("64-bit") ? 8
                                         : 0;
    if (align == 0) return 0;
    // The FORMAT line's '\n' and the empty line's come before the data.
    const int rest = static_cast<int>((offset + 2) % align);
    return rest ? align - rest : 0;
}

std::string InfoHeader::serialize(int64_t start_offset) const {
    // The header's own identification line when it has a usable one: rgbe.c writes "#?RGBE", and
    // a picture read and written again keeps what its first line said.
    const bool own_id = id_line_.size() > 2 && id_line_.compare(0, 2, "#?") == 0 &&
                        id_line_.find_first_of("\r\n") == std::string::npos;
    std::string out = (own_id ? id_line_ : std::string("#?RADIANCE")) + "\n";
    for (const std::string& line : lines_) {
        out += line;
        out += '\n';
    }
    if (format_) {
        out += "FORMAT=" + *format_;
        const int64_t end = start_offset + static_cast<int64_t>(out.size());
        out.append(static_cast<size_t>(format_line_padding(*format_, end)), ' ');
        out += '\n';
    }
    out += '\n';
    return out;
}

// ---- reading ----

namespace {

// Reads the header's lines from `offset` to its empty line, handing each (without its '\n') to
// on_line(line, offset of the line, whether it is the first), and sets *end_offset after the
// empty line; the header of every reader has its bytes checked here.
template <class OnLine>
Status scan_header_lines(const ByteSource& source, int64_t offset, int64_t* end_offset,
                         const HeaderLimits& limits, OnLine on_line) {
    // Small reads: most headers are a few hundred bytes, and a header-only open should fetch
    // little beyond the header (at most one read's worth) through a slow stream.
    std::vector<uint8_t> chunk(1 << 10);
    std::string line;
    int64_t pos = offset;  // offset of the next unread byte
    int64_t line_start = offset;
    bool first_line = true;
    for (;;) {
        size_t got = 0;
        RADIANCE_TRY(
            source.read_at(pos, chunk.data(), chunk.size(), &got).in_source(source.name()));
        if (pos == offset && got > 0 && (chunk[0] < 0x20 || chunk[0] > 0x7e))
            return Status::failure(
                       ErrorKind::BadHeader,
                       "not a Radiance file (the header must start with printable text)")
                .in_source(source.name())
                .at_offset(offset);
        if (got == 0)
            return Status::failure(ErrorKind::Truncated,
                                   pos == offset
                                       ? "empty file: no information header"
                                       : "the information header has no end (no empty line)")
                .in_source(source.name())
                .at_offset(pos);
        const uint8_t* p = chunk.data();
        const uint8_t* end = p + got;
        while (p < end) {
            const auto* nl = static_cast<const uint8_t*>(std::memchr(p, '\n', size_t(end - p)));
            if (!nl) {
                line.append(reinterpret_cast<const char*>(p), size_t(end - p));
                p = end;
                break;
            }
            line.append(reinterpret_cast<const char*>(p), size_t(nl - p));
            p = nl + 1;
            const int64_t next = pos + (p - chunk.data());
            if (line.empty() || line == "\r") {
                *end_offset = next;
                return {};
            }
            on_line(std::move(line), line_start, first_line);
            first_line = false;
            line.clear();
            line_start = next;
        }
        pos += static_cast<int64_t>(got);
        if (pos - offset > limits.max_bytes)
            return Status::failure(ErrorKind::TooLarge, "information header longer than " +
                                                            std::to_string(limits.max_bytes) +
                                                            " bytes")
                .in_source(source.name())
                .at_offset(line_start);
    }
}

bool is_id_line(const std::string& line) { return line.compare(0, 2, "#?") == 0; }

}  // namespace

Status read_info_header(const ByteSource& source, int64_t offset, InfoHeader* out,
                        int64_t* end_offset, const HeaderLimits& limits) {
    InfoHeader header;
    bool any_line = false;
    RADIANCE_TRY(scan_header_lines(source, offset, end_offset, limits,
                                   [&](std::string&& line, int64_t line_start, bool first) {
                                       any_line = true;
                                       if (first && is_id_line(line)) {
                                           if (!line.empty() && line.back() == '\r')
                                               line.pop_back();
                                           header.set_id_line(std::move(line));
                                           return;
                                       }
                                       if (first)
                                           header.add_warning("no identification line (#?...)");
                                       header.add_line(std::move(line), line_start);
                                   }));
    if (!any_line) header.add_warning("no identification line (#?...)");
    *out = std::move(header);
    return {};
}

Status read_header_for_kind(const ByteSource& source, int64_t offset, InfoHeader* out,
                            int64_t* end_offset) {
    InfoHeader header;
    RADIANCE_TRY(scan_header_lines(source, offset, end_offset, HeaderLimits{},
                                   [&](std::string&& line, int64_t line_start, bool first) {
                                       if (first && is_id_line(line)) return;
                                       for (const char* name : {"FORMAT=", "NROWS=", "NCOLS="})
                                           if (line.compare(0, std::strlen(name), name) == 0) {
                                               header.add_line(std::move(line), line_start);
                                               return;
                                           }
                                   }));
    *out = std::move(header);
    return {};
}

}  // namespace radiance
