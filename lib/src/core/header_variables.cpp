// SPDX-License-Identifier: Apache-2.0
// The table of known header variables: how each is recognised, parsed and accumulated.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "header_variables.hpp"

namespace radiance {
namespace {

std::string trim(const std::string& s) {
    size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
    return s.substr(b, e - b);
}

// Parse up to `count` reals from text, the way C's atof reads each (leading blanks, then a number;
// anything after the last needed number is ignored). True only if all `count` parsed and finite.
bool parse_reals(const std::string& text, int count, double* out) {
    const char* p = text.data();
    const char* const end = p + text.size();
    for (int i = 0; i < count; ++i) {
        double v = 0;
        if (!parse_number(p, end, &v, &p) || !std::isfinite(v)) return false;
        out[i] = v;
    }
    return true;
}

bool parse_int(const std::string& text, int* out) {
    const char* p = text.c_str();
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(p, &end, 10);
    if (end == p || errno == ERANGE || v < INT32_MIN || v > INT32_MAX) return false;
    *out = static_cast<int>(v);
    return true;
}

bool all_positive(const double* v, int n) {
    for (int i = 0; i < n; ++i)
        if (!(v[i] > 0)) return false;
    return true;
}

// Cumulative products (EXPOSURE, COLORCORR, PIXASPECT) are divided into pixel values, so each must
// stay a normal double: many sensible lines (say four of EXPOSURE=1e-200) would otherwise give 0
// or Inf, and every pixel would come out Inf or 0.
bool product_stays_normal(double product, double factor) { return std::isnormal(product * factor); }

// The rendering programs whose command lines carry view options (Radiance's isview()).
bool is_view_command(const std::string& line) {
    size_t b = line.find_first_not_of(" \t");
    if (b == std::string::npos) return false;
    size_t e = line.find_first_of(" \t", b);
    std::string word = line.substr(b, e == std::string::npos ? std::string::npos : e - b);
    const size_t slash = word.rfind('/');
    if (slash != std::string::npos) word = word.substr(slash + 1);
    for (const char* program : {"rpict", "rvu", "rpiece", "rxpiece", "pinterp", "rview"})
        if (word.compare(0, std::strlen(program), program) == 0) return true;
    return false;
}

}  // namespace

using H = HeaderVariableTable;

void H::format(InfoHeader& h, const std::string& v) { h.set_format(v); }

// A cumulative variable: multiply `count` running products by the positive numbers of one line's
// value. A line that does not parse, or would take a product out of double's normal range, is
// ignored with a warning. True if the products changed.
bool H::multiply(InfoHeader& h, const char* name, const std::string& v, int count,
                 double* products) {
    double x[3];
    if (!parse_reals(v, count, x) || !all_positive(x, count)) {
        // EXPOSURE=0 is common (FreeImage and Photoshop write it for "unknown"): dividing by it
        // would make every pixel infinite, so, like any value that is not positive, it counts as
        // no line at all.
        h.warnings_.push_back(std::string(name) + "=" + v + " ignored: not " +
                              (count == 1 ? "a positive number" : "three positive numbers") +
                              "; read as if the line were absent");
        return false;
    }
    for (int i = 0; i < count; ++i)
        if (!product_stays_normal(products[i], x[i])) {
            h.warnings_.push_back(std::string(name) + "=" + v +
                                  " ignored: the product leaves the range of double");
            return false;
        }
    for (int i = 0; i < count; ++i) products[i] *= x[i];
    return true;
}

void H::exposure(InfoHeader& h, const std::string& v) {
    if (multiply(h, "EXPOSURE", v, 1, &h.exposure_)) h.has_exposure_ = true;
}

void H::colorcorr(InfoHeader& h, const std::string& v) {
    if (multiply(h, "COLORCORR", v, 3, h.colorcorr_.data())) h.has_colorcorr_ = true;
}

void H::pixaspect(InfoHeader& h, const std::string& v) {
    if (multiply(h, "PIXASPECT", v, 1, &h.pixaspect_)) h.has_pixaspect_ = true;
}

void H::primaries(InfoHeader& h, const std::string& v) {
    Chromaticities p;
    // Unspecified, as the writer meant (Photoshop's zeros) or as good as: the picture then has
    // Radiance's standard primaries, exactly as one without the line, even after an earlier line.
    if (!parse_reals(v, 8, p.data())) {
        h.warnings_.push_back("PRIMARIES=" + v +
                              " ignored: not eight finite numbers; read as a picture without "
                              "PRIMARIES");
        h.primaries_.reset();
        return;
    }
    if (const auto why = degenerate_chromaticities(p)) {
        h.warnings_.push_back("PRIMARIES=" + v + " ignored: " + *why +
                              "; read as a picture without PRIMARIES");
        h.primaries_.reset();
        return;
    }
    h.primaries_ = p;
}

void H::view(InfoHeader& h, const std::string& v) {
    // Radiance scans a VIEW= line from its second word, so text glued to "VIEW=" (as in
    // "VIEW=-vh 33") is not an option.
    size_t start = 0;
    if (!v.empty() && !std::isspace(static_cast<unsigned char>(v[0])))
        start = std::min(v.size(), v.find_first_of(" \t"));
    apply_view_words(h, v.substr(start));
}

void H::apply_view_words(InfoHeader& h, const std::string& words) {
    if (h.view_.apply_options(words) > 0) h.has_view_ = true;
}

void H::software(InfoHeader& h, const std::string& v) { h.software_ = trim(v); }

void H::capdate(InfoHeader& h, const std::string& v) {
    if (auto t = CalendarTime::parse(v)) h.capdate_ = t;
    else h.warnings_.push_back("CAPDATE=" + v + " ignored: not YYYY:MM:DD hh:mm:ss");
}

void H::gmt(InfoHeader& h, const std::string& v) {
    if (auto t = CalendarTime::parse(v)) h.gmt_ = t;
    else h.warnings_.push_back("GMT=" + v + " ignored: not YYYY:MM:DD hh:mm:ss");
}

void H::latlong(InfoHeader& h, const std::string& v) {
    double ll[2];
    if (!parse_reals(v, 2, ll)) {
        h.warnings_.push_back("LATLONG=" + v + " ignored: not two numbers");
        return;
    }
    h.latlong_ = LatLong{ll[0], ll[1]};
}

void H::frame(InfoHeader& h, const std::string& v) {
    int f;
    if (parse_int(v, &f)) h.frame_ = f;
    else h.warnings_.push_back("FRAME=" + v + " ignored: not an integer");
}

void H::ncomp(InfoHeader& h, const std::string& v) {
    int n;
    if (parse_int(v, &n)) h.ncomp_ = n;
    else h.warnings_.push_back("NCOMP=" + v + " ignored: not an integer");
}

// NROWS and NCOLS are read as C's atoi reads them (Radiance's readers do): leading blanks, a sign,
// digits, and whatever follows ignored. A value without digits or beyond int is ignored.
static bool parse_leading_int(const std::string& v, int* out) {
    const char* p = v.c_str();
    while (*p == ' ' || *p == '\t') ++p;
    char* end = nullptr;
    errno = 0;
    const long n = std::strtol(p, &end, 10);
    if (end == p || errno == ERANGE || n < INT32_MIN || n > INT32_MAX) return false;
    *out = static_cast<int>(n);
    return true;
}

void H::nrows(InfoHeader& h, const std::string& v) {
    int n;
    if (parse_leading_int(v, &n)) h.nrows_ = n;
    else h.warnings_.push_back("NROWS=" + v + " ignored: not an integer");
}

void H::ncols(InfoHeader& h, const std::string& v) {
    int n;
    if (parse_leading_int(v, &n)) h.ncols_ = n;
    else h.warnings_.push_back("NCOLS=" + v + " ignored: not an integer");
}

// Radiance's isbigendian(): true only when the value starts with '1' (after blanks).
void H::big_endian(InfoHeader& h, const std::string& v) {
    const size_t b = v.find_first_not_of(" \t");
    h.big_endian_ = b != std::string::npos && v[b] == '1';
}

void H::wavelength_splits(InfoHeader& h, const std::string& v) {
    std::array<double, 4> wl;
    if (!parse_reals(v, 4, wl.data())) {
        h.warnings_.push_back("WAVELENGTH_SPLITS=" + v + " ignored: not four numbers");
        return;
    }
    h.splits_ = wl;
}

const std::vector<HeaderVariable>& H::all() {
    static const std::vector<HeaderVariable> table{
        {"FORMAT", &H::format},
        {"EXPOSURE", &H::exposure},
        {"COLORCORR", &H::colorcorr},
        {"PIXASPECT", &H::pixaspect},
        {"PRIMARIES", &H::primaries},
        {"VIEW", &H::view},
        {"SOFTWARE", &H::software},
        {"CAPDATE", &H::capdate},
        {"GMT", &H::gmt},
        {"LATLONG", &H::latlong},
        {"FRAME", &H::frame},
        {"NCOMP", &H::ncomp},
        {"NROWS", &H::nrows},
        {"NCOLS", &H::ncols},
        {"BigEndian", &H::big_endian},
        {"WAVELENGTH_SPLITS", &H::wavelength_splits},
    };
    return table;
}

const HeaderVariable* H::find(const std::string& line, std::string* value) {
    for (const HeaderVariable& var : all()) {
        const size_t n = std::strlen(var.name);
        // Radiance matches "NAME=" exactly: no blank before '='.
        if (line.size() > n && line.compare(0, n, var.name) == 0 && line[n] == '=') {
            *value = line.substr(n + 1);
            if (!value->empty() && value->back() == '\r') value->pop_back();
            return &var;
        }
    }
    return nullptr;
}

void H::apply(InfoHeader& h, const std::string& line) {
    std::string value;
    const HeaderVariable* var = find(line, &value);
    apply(h, line, var, value);
}

void H::apply(InfoHeader& h, const std::string& line, const HeaderVariable* var,
              const std::string& value) {
    if (var) {
        var->apply(h, value);
    } else if (is_view_command(line)) {
        std::string text = line;
        if (!text.empty() && text.back() == '\r') text.pop_back();
        apply_view_words(h, text);
    }
}

}  // namespace radiance
