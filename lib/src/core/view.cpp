// SPDX-License-Identifier: Apache-2.0
#include "radiance/view.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>
#include <vector>

#include "radiance/info_header.hpp"

namespace radiance {
namespace {

// A whole word that is a finite number, read as in the C locale whatever the host process set.
bool parse_real(std::string_view word, double* out) {
    const char* end = word.data() + word.size();
    const char* stop = nullptr;
    double v = 0;
    if (!parse_number(word.data(), end, &v, &stop) || stop != end || !std::isfinite(v))
        return false;
    *out = v;
    return true;
}

// Parse `count` reals from words[i+1..]; true if all are there and numeric.
bool parse_reals(const std::vector<std::string_view>& words, size_t i, int count, double* out) {
    if (i + static_cast<size_t>(count) >= words.size()) return false;
    for (int k = 0; k < count; ++k)
        if (!parse_real(words[i + 1 + static_cast<size_t>(k)], &out[k])) return false;
    return true;
}

// Apply the view option at words[i]; returns how many following words it used, or -1 if
// words[i] is not a well-formed view option.
int apply_option(View& view, const std::vector<std::string_view>& words, size_t i) {
    const std::string_view w = words[i];
    if (w.size() < 3 || w[0] != '-' || w[1] != 'v') return -1;
    if (w[2] == 't') {
        if (w.size() != 4 || !is_view_type(w[3])) return -1;
        view.type = w[3];
        return 0;
    }
    if (w.size() != 3) return -1;
    double v[3];
    std::array<double, 3>* vector = nullptr;
    double* scalar = nullptr;
    switch (w[2]) {
        case 'p': vector = &view.position; break;
        case 'd': vector = &view.direction; break;
        case 'u': vector = &view.up; break;
        case 'h': scalar = &view.horizontal; break;
        case 'v': scalar = &view.vertical; break;
        case 'o': scalar = &view.fore; break;
        case 'a': scalar = &view.aft; break;
        case 's': scalar = &view.shift; break;
        case 'l': scalar = &view.lift; break;
        case 'f': return i + 1 < words.size() ? 1 : -1;  // a view file: not ours to open
        default: return -1;
    }
    if (vector) {
        if (!parse_reals(words, i, 3, v)) return -1;
        *vector = {v[0], v[1], v[2]};
        return 3;
    }
    if (!parse_reals(words, i, 1, v)) return -1;
    *scalar = v[0];
    return 1;
}

// `v` as printf's %.<digits>g prints it in the C locale, which std::to_chars's general format
// with a precision is defined to match (and without printf's cost: a header has many views).
std::string g(int digits, double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
    return std::string(buf, r.ptr);
}

}  // namespace

bool is_view_type(char type) { return type && std::strchr("vlahsc", type) != nullptr; }

int View::apply_options(const std::string& text) {
    // Views in headers are a few dozen words: no allocation per word.
    std::vector<std::string_view> words;
    words.reserve(32);
    const std::string_view all(text);
    const char* const spaces = " \t\n\r\f\v";
    for (size_t b = all.find_first_not_of(spaces); b != std::string_view::npos;) {
        const size_t e = std::min(all.find_first_of(spaces, b), all.size());
        words.push_back(all.substr(b, e - b));
        b = all.find_first_not_of(spaces, e);
    }
    int applied = 0;
    for (size_t i = 0; i < words.size(); ++i) {
        const int used = apply_option(*this, words, i);
        if (used < 0) continue;
        ++applied;
        i += static_cast<size_t>(used);
    }
    return applied;
}

std::string View::to_options() const {
    // Radiance normalises the up vector when it sets a view, and prints it so.
    std::array<double, 3> u = up;
    const double len = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    if (len > 0)
        for (double& c : u) c /= len;
    std::string s = "-vt";
    s += type;
    s += " -vp " + g(7, position[0]) + " " + g(7, position[1]) + " " + g(7, position[2]);
    s += " -vd " + g(7, direction[0]) + " " + g(7, direction[1]) + " " + g(7, direction[2]);
    s += " -vu " + g(5, u[0]) + " " + g(5, u[1]) + " " + g(5, u[2]);
    s += " -vh " + g(5, horizontal) + " -vv " + g(5, vertical);
    s += " -vo " + g(5, fore) + " -va " + g(5, aft);
    s += " -vs " + g(5, shift) + " -vl " + g(5, lift);
    return s;
}

bool View::operator==(const View& o) const {
    return type == o.type && position == o.position && direction == o.direction && up == o.up &&
           horizontal == o.horizontal && vertical == o.vertical && shift == o.shift &&
           lift == o.lift && fore == o.fore && aft == o.aft;
}

}  // namespace radiance
