// SPDX-License-Identifier: Apache-2.0
// Running Radiance's programs from the layer cross-checks: pyradiance's (rtrace, rpict, vwrays,
// oconv, ...) and the reference tools built from Radiance's sources (rcode_depth, rcode_norm,
// rcode_ident, rtpict, rxpict), each test in a scratch folder of its own.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace radiance::test {

struct RadiancePrograms {
    std::string radiance_bin;   // pyradiance's bin folder
    std::string radiance_lib;   // its lib folder (RAYPATH)
    std::string reference_bin;  // the reference tools' bin folder
    std::string reference_lib;  // their lib folder (rxpict's rayinit.cal)
    std::string missing;        // what is not there; empty when everything is

    // Found once: RADIANCE_BIN or the pyradiance of RADIANCE_PYTHON, and RADIANCE_REF_DIR.
    static const RadiancePrograms& get();
};

// A scratch folder, removed with everything in it when the object goes.
class ScratchDir {
public:
    ScratchDir();
    ~ScratchDir();
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const std::string& path() const { return path_; }
    std::string file(const std::string& name) const { return path_ + "/" + name; }
    void write(const std::string& name, const std::string& bytes) const;
    std::string read(const std::string& name) const;  // empty if absent

    // Run a shell command line in the folder with Radiance's programs on PATH and RAYPATH set
    // (and RXRAYPATH, for `RAYPATH=$RXRAYPATH rxpict ...`); true on exit status 0, else false
    // with the command and its standard error in *why.
    bool run(const std::string& command, std::string* why) const;

private:
    std::string path_;
};

// Little-endian float32 bytes as floats (the -ff output of Radiance's decoders).
std::vector<float> floats_of(const std::string& bytes);

}  // namespace radiance::test
