// SPDX-License-Identifier: Apache-2.0
// The information header shared by Radiance pictures and octrees.
//
// The header is kept as what it is in the file, a history of text lines, and the known variables
// are derived from those lines with Radiance's rules (EXPOSURE, COLORCORR and PIXASPECT multiply,
// VIEW options accumulate, the others take their last value). FORMAT lines are held apart, as
// Radiance's own reader does, because a writer always puts a fresh FORMAT line last.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "radiance/byte_io.hpp"
#include "radiance/status.hpp"
#include "radiance/view.hpp"

namespace radiance {

struct CalendarTime {
    int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
    bool operator==(const CalendarTime& o) const;
    // "YYYY:MM:DD hh:mm:ss", the layout of CAPDATE=, GMT= and EXIF DateTime.
    std::string to_string() const;
    static std::optional<CalendarTime> parse(const std::string& text);

    // Seconds since 1970-01-01 00:00:00 of this time read as UTC, in the proleptic Gregorian
    // calendar (so GMT minus CAPDATE is the local time's offset from UTC), and back.
    int64_t seconds_since_epoch() const;
    static CalendarTime from_seconds_since_epoch(int64_t seconds);
};

// Chromaticities in Radiance's (and OpenEXR's) order: rx ry gx gy bx by wx wy.
using Chromaticities = std::array<double, 8>;

// Radiance's standard primaries with an equal-energy white.
constexpr Chromaticities kStandardPrimaries{0.640, 0.330, 0.290,   0.600,
                                            0.150, 0.060, 1.0 / 3, 1.0 / 3};
// The "primaries" that mark CIE XYZ data.
constexpr Chromaticities kXyzPrimaries{1, 0, 0, 1, 0, 0, 1.0 / 3, 1.0 / 3};

// Radiance's wavelength splits (nm) when a header has no WAVELENGTH_SPLITS: longest, red/green,
// green/blue, shortest.
constexpr std::array<double, 4> kDefaultWavelengthSplits{780, 588, 480, 380};

// Why chromaticities define no colour space, or nullopt when they do define one: a coordinate that
// is not finite, all eight zero (what Photoshop writes for "unspecified"), a white with y <= 0,
// three primaries on one line, or a white on the line through two of them (a primary that would
// add nothing to white). A header's PRIMARIES line with such values counts as absent.
std::optional<std::string> degenerate_chromaticities(const Chromaticities& c);

struct LatLong {
    double latitude = 0;   // degrees north
    double longitude = 0;  // degrees east
};

class InfoHeader {
public:
    // ---- the lines, as in the file ----

    // The first line when it starts with "#?" (e.g. "#?RADIANCE", "#?RGBE"); empty when the file
    // has no identification line.
    const std::string& id_line() const { return id_line_; }
    // Every line after the identification line except FORMAT lines, verbatim, without the '\n'
    // (a '\r' of a CRLF file is kept).
    const std::vector<std::string>& lines() const { return lines_; }
    // Lines that are not one of the known variables below: command lines and unknown variables.
    std::vector<std::string> history() const;
    // Where the last line setting the named variable ("REFDEPTH", "NCOMP", ...) starts in its
    // file, for error messages; -1 when there is none or the header was not read from a file.
    int64_t variable_offset(const std::string& name) const;
    // Where lines()[i] starts in its file; -1 when unknown.
    int64_t line_offset(size_t i) const { return line_offsets_[i]; }

    // Append a line (no '\n'); known variables in it update the derived values. `offset`, when
    // known, is where the line starts in its file (kept for the FORMAT line, for error messages).
    void add_line(std::string line, int64_t offset = -1);
    // Remove every line of the named variable (e.g. "EXPOSURE") and reset what it derived.
    void remove_variable(const std::string& name);
    void set_id_line(std::string id) { id_line_ = std::move(id); }

    // ---- derived values ----

    bool has_format() const { return format_.has_value(); }
    const std::string& format() const;  // "" when absent (Radiance then assumes RGBE)
    // An empty (or blank) value means no format at all, as for Radiance, which then assumes RGBE.
    void set_format(std::string format);
    // Where the FORMAT line that counts starts in the file; -1 if unknown.
    int64_t format_offset() const { return format_offset_; }

    double exposure() const { return exposure_; }  // product of all EXPOSURE lines, 1 if none
    bool has_exposure() const { return has_exposure_; }
    const std::array<double, 3>& colorcorr() const { return colorcorr_; }  // per-channel product
    bool has_colorcorr() const { return has_colorcorr_; }
    double pixaspect() const { return pixaspect_; }  // product: pixel height / width
    bool has_pixaspect() const { return has_pixaspect_; }
    const std::optional<Chromaticities>& primaries() const { return primaries_; }
    bool has_view() const { return has_view_; }
    const View& view() const { return view_; }  // accumulated; the standard view if none
    const std::optional<std::string>& software() const { return software_; }
    const std::optional<CalendarTime>& capdate() const { return capdate_; }
    const std::optional<CalendarTime>& gmt() const { return gmt_; }
    const std::optional<LatLong>& latlong() const { return latlong_; }
    const std::optional<int>& frame() const { return frame_; }
    const std::optional<int>& ncomp() const { return ncomp_; }
    // NROWS= and NCOLS= (matrices, and render layers without a resolution line); BigEndian= (the
    // byte order of binary data; Radiance takes a value starting with '1' as big-endian).
    const std::optional<int>& nrows() const { return nrows_; }
    const std::optional<int>& ncols() const { return ncols_; }
    const std::optional<bool>& big_endian() const { return big_endian_; }
    const std::optional<std::array<double, 4>>& wavelength_splits() const { return splits_; }

    // Things a reader tolerated but a user may want to know (missing id line, ignored values).
    const std::vector<std::string>& warnings() const { return warnings_; }
    // A warning of the reader's own (not derived from a line): it stays when lines are removed.
    void add_warning(std::string warning);

    // ---- variables written the way Radiance's programs write them ----
    void add_exposure(double value);                              // EXPOSURE=%.4e
    void add_colorcorr(const std::array<double, 3>& cc);          // COLORCORR= %f %f %f
    void add_pixaspect(double value);                             // PIXASPECT=%f
    void add_primaries(const Chromaticities& p);                  // PRIMARIES= %.4f x8
    void add_view(const View& view);                              // VIEW= -vt...
    void add_software(const std::string& software);               // SOFTWARE= text
    void add_capdate(const CalendarTime& t);                      // CAPDATE= YYYY:MM:DD hh:mm:ss
    void add_gmt(const CalendarTime& t);                          // GMT= ...
    void add_latlong(const LatLong& ll);                          // LATLONG= %.6f %.6f
    void add_frame(int frame);                                    // FRAME=%d
    void add_ncomp(int ncomp);                                    // NCOMP=%d
    void add_nrows(int nrows);                                    // NROWS=%d
    void add_ncols(int ncols);                                    // NCOLS=%d
    void add_big_endian(bool big_endian);                         // BigEndian=1 or 0
    void add_wavelength_splits(const std::array<double, 4>& wl);  // WAVELENGTH_SPLITS= %g x4

    // The header as Radiance writes it: the identification line (id_line(), or "#?RADIANCE" when
    // there is none), the lines, "FORMAT=..." when a format is set,
    // then the empty line that ends it. The FORMAT line is padded with spaces as Radiance's
    // fputformat() pads it, so that binary data after the header starts at a multiple of its
    // element size (see format_line_padding); `start_offset` is where the header starts in its
    // file.
    std::string serialize(int64_t start_offset = 0) const;

private:
    friend class HeaderVariableTable;
    void derive(const std::string& line);
    void rederive();

    std::string id_line_;
    std::vector<std::string> lines_;
    std::vector<int64_t> line_offsets_;  // where each line starts in its file; -1 if unknown
    std::optional<std::string> format_;
    int64_t format_offset_ = -1;
    std::string empty_;
    double exposure_ = 1;
    bool has_exposure_ = false;
    std::array<double, 3> colorcorr_{1, 1, 1};
    bool has_colorcorr_ = false;
    double pixaspect_ = 1;
    bool has_pixaspect_ = false;
    std::optional<Chromaticities> primaries_;
    bool has_view_ = false;
    View view_;
    std::optional<std::string> software_;
    std::optional<CalendarTime> capdate_, gmt_;
    std::optional<LatLong> latlong_;
    std::optional<int> frame_, ncomp_, nrows_, ncols_;
    std::optional<bool> big_endian_;
    std::optional<std::array<double, 4>> splits_;
    std::vector<std::string> warnings_;  // add_warning's, then those of the lines
    size_t added_warnings_ = 0;          // how many of warnings_ came from add_warning
};

struct HeaderLimits {
    // A header larger than this is refused (a guard against endless text fed to a reader).
    int64_t max_bytes = 16 << 20;
};

// Read the header that starts at `offset` of `source`, up to and including its empty line.
// *end_offset receives the offset of the first byte after the empty line.
// Errors: first byte not printable ASCII (not a Radiance file), end of data before the empty line,
// header over the limit.
Status read_info_header(const ByteSource& source, int64_t offset, InfoHeader* out,
                        int64_t* end_offset, const HeaderLimits& limits = {});

// The same header read for what tells a file's kind: *out gets only its FORMAT, NROWS and NCOLS
// lines (no identification line, no warnings), so that telling a kind does not cost interpreting
// every line (views, dates, primaries) a reader will interpret anyway.
Status read_header_for_kind(const ByteSource& source, int64_t offset, InfoHeader* out,
                            int64_t* end_offset);

// The spaces Radiance's fputformat() puts after "FORMAT=<format>" when that text ends at `offset`
// of its file: enough for the data after the header to start at a multiple of 2 (16-bit formats),
// 4 (float, 32-bit) or 8 (double, 64-bit) bytes; none for pictures and other formats.
int format_line_padding(const std::string& format, int64_t offset);

// Format a double the way C's printf does in the "C" locale with the given conversion (e.g.
// "%.4e"), whatever the process's locale: the one home for numbers written as text.
std::string format_number(const char* printf_format, double value);

// Read a number from [begin, end) the way C's strtod does in the "C" locale, whatever the
// process's locale: leading white space, a sign, decimal or hexadecimal digits with an exponent,
// "inf" or "nan", within the next word (up to white space; words of 512 bytes and more are
// refused). *stop receives the first character not used; false (and *stop = begin) when no
// number starts there.
bool parse_number(const char* begin, const char* end, double* out, const char** stop);
// The same as strtof reads it: rounded once, straight to float (as scanf's "%f" reads it).
bool parse_number(const char* begin, const char* end, float* out, const char** stop);

}  // namespace radiance
