// SPDX-License-Identifier: Apache-2.0
#include "radiance_programs.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>

namespace radiance::test {
namespace {

bool executable(const std::string& path) { return access(path.c_str(), X_OK) == 0; }

std::string env(const char* name) {
    const char* v = std::getenv(name);
    return v ? v : "";
}

// The output of a command, its trailing newline removed; empty when it fails.
std::string output_of(const std::string& command) {
    std::string out;
    if (FILE* p = popen(command.c_str(), "r")) {
        char buf[4096];
        for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
        if (pclose(p) != 0) out.clear();
    }
    while (!out.empty() && out.back() == '\n') out.pop_back();
    return out;
}

std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

RadiancePrograms find_programs() {
    RadiancePrograms p;
    p.radiance_bin = env("RADIANCE_BIN");
    if (p.radiance_bin.empty() && !env("RADIANCE_PYTHON").empty())
        p.radiance_bin = output_of(quoted(env("RADIANCE_PYTHON")) +
                                   " -c 'import os, pyradiance; print(os.path.join(os.path."
                                   "dirname(pyradiance.__file__), \"bin\"))' 2>/dev/null");
    if (!executable(p.radiance_bin + "/rtrace")) {
        p.missing =
            "Radiance's programs (pyradiance's rtrace; set RADIANCE_BIN or RADIANCE_PYTHON)";
        return p;
    }
    p.radiance_lib = p.radiance_bin.substr(0, p.radiance_bin.rfind('/')) + "/lib";
    const std::string ref = env("RADIANCE_REF_DIR");
    p.reference_bin = ref + "/bin";
    p.reference_lib = ref + "/lib";
    for (const char* tool : {"rcode_depth", "rcode_norm", "rcode_ident", "rtpict", "rxpict"})
        if (ref.empty() || !executable(p.reference_bin + "/" + tool)) {
            p.missing = std::string("Radiance's reference tool ") + tool +
                        " (built into RADIANCE_REF_DIR by the radiance_reference_tools test)";
            return p;
        }
    return p;
}

}  // namespace

const RadiancePrograms& RadiancePrograms::get() {
    static const RadiancePrograms programs = find_programs();
    return programs;
}

ScratchDir::ScratchDir() {
    std::string pattern = (env("TMPDIR").empty() ? "/tmp" : env("TMPDIR")) + "/layers-XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    if (mkdtemp(name.data())) path_ = name.data();
}

ScratchDir::~ScratchDir() {
    if (!path_.empty()) std::system(("rm -rf " + quoted(path_)).c_str());
}

void ScratchDir::write(const std::string& name, const std::string& bytes) const {
    std::ofstream(file(name), std::ios::binary) << bytes;
}

std::string ScratchDir::read(const std::string& name) const {
    std::ifstream in(file(name), std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

bool ScratchDir::run(const std::string& command, std::string* why) const {
    const RadiancePrograms& p = RadiancePrograms::get();
    // pyradiance's programs take its rayinit.cal; rxpict (built from Radiance's master) its own,
    // through RAYPATH=$RXRAYPATH in the command, as the fixture script runs it.
    const std::string script =
        "cd " + quoted(path_) +
        " && export PATH=" + quoted(p.reference_bin + ":" + p.radiance_bin + ":/usr/bin:/bin") +
        " RAYPATH=" + quoted(".:" + p.radiance_lib) +
        " RXRAYPATH=" + quoted(".:" + p.reference_lib + ":" + p.radiance_lib) + " && { " + command +
        " ; } 2> stderr.txt";
    const int status = std::system(("bash -c " + quoted(script)).c_str());
    if (status == 0) return true;
    *why = command + "\n  exited " + std::to_string(status) + ": " + read("stderr.txt");
    return false;
}

std::vector<float> floats_of(const std::string& bytes) {
    std::vector<float> v(bytes.size() / 4);
    std::memcpy(v.data(), bytes.data(), v.size() * 4);
    return v;
}

}  // namespace radiance::test
