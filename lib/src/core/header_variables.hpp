// SPDX-License-Identifier: Apache-2.0
// Internal: the table of known header variables, shared by the parser and the writer.
#pragma once

#include <string>
#include <vector>

#include "radiance/info_header.hpp"

namespace radiance {

struct HeaderVariable {
    const char* name;  // without the '='
    void (*apply)(InfoHeader& header, const std::string& value);
};

// A friend of InfoHeader: each rule updates the derived values from one line's value.
class HeaderVariableTable {
public:
    static const std::vector<HeaderVariable>& all();
    // The variable a line sets, with its value (after '=', a CRLF's '\r' removed); nullptr for
    // command lines and unknown variables.
    static const HeaderVariable* find(const std::string& line, std::string* value);
    // Update the derived values for one line (variables, and view options on rendering
    // command lines).
    static void apply(InfoHeader& header, const std::string& line);
    // The same for a line whose find() is known: `var` and `value` are what it gave.
    static void apply(InfoHeader& header, const std::string& line, const HeaderVariable* var,
                      const std::string& value);

private:
    static bool multiply(InfoHeader& h, const char* name, const std::string& value, int count,
                         double* products);
    static void format(InfoHeader&, const std::string&);
    static void exposure(InfoHeader&, const std::string&);
    static void colorcorr(InfoHeader&, const std::string&);
    static void pixaspect(InfoHeader&, const std::string&);
    static void primaries(InfoHeader&, const std::string&);
    static void view(InfoHeader&, const std::string&);
    static void apply_view_words(InfoHeader&, const std::string& words);
    static void software(InfoHeader&, const std::string&);
    static void capdate(InfoHeader&, const std::string&);
    static void gmt(InfoHeader&, const std::string&);
    static void latlong(InfoHeader&, const std::string&);
    static void frame(InfoHeader&, const std::string&);
    static void ncomp(InfoHeader&, const std::string&);
    static void nrows(InfoHeader&, const std::string&);
    static void ncols(InfoHeader&, const std::string&);
    static void big_endian(InfoHeader&, const std::string&);
    static void wavelength_splits(InfoHeader&, const std::string&);
};

}  // namespace radiance
