// SPDX-License-Identifier: Apache-2.0
#include "radiance/view.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

namespace radiance {
namespace {

bool parse_real(const std::string& word, double* out) {
    if (word.empty()) return false;
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (end != word.c_str() + word.size() || !std::isfinite(v)) return false;
    *out = v;
    return true;
}

// Parse `count` reals from words[i+1..]; true if all are there and numeric.
bool parse_reals(const std::vector<std::string>& words, size_t i, int count, double* out) {
    if (i + static_cast<size_t>(count) >= words.size()) return false;
    for (int k = 0; k < count; ++k)
        if (!parse_real(words[i + 1 + static_cast<size_t>(k)], &out[k])) return false;
    return true;
}

// Apply the view option at words[i]; returns how many following words it used, or -1 if
// words[i] is not a well-formed view option.
int apply_option(View& view, const std::vector<std::string>& words, size_t i) {
    const std::string& w = words[i];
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

std::string g(const char* fmt, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

}  // namespace

bool is_view_type(char type) { return type && std::strchr("vlahsc", type) != nullptr; }

int View::apply_options(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> words;
    for (std::string w; in >> w;) words.push_back(w);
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
    s += " -vp " + g("%.7g", position[0]) + " " + g("%.7g", position[1]) + " " +
         g("%.7g", position[2]);
    s += " -vd " + g("%.7g", direction[0]) + " " + g("%.7g", direction[1]) + " " +
         g("%.7g", direction[2]);
    s += " -vu " + g("%.5g", u[0]) + " " + g("%.5g", u[1]) + " " + g("%.5g", u[2]);
    s += " -vh " + g("%.5g", horizontal) + " -vv " + g("%.5g", vertical);
    s += " -vo " + g("%.5g", fore) + " -va " + g("%.5g", aft);
    s += " -vs " + g("%.5g", shift) + " -vl " + g("%.5g", lift);
    return s;
}

bool View::operator==(const View& o) const {
    return type == o.type && position == o.position && direction == o.direction && up == o.up &&
           horizontal == o.horizontal && vertical == o.vertical && shift == o.shift &&
           lift == o.lift && fore == o.fore && aft == o.aft;
}

}  // namespace radiance
