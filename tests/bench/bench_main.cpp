// SPDX-License-Identifier: Apache-2.0
// radiance-bench: what decoding, encoding, and opening and closing Radiance pictures cost through
// this library, its OpenImageIO plugin, OIIO's builtin hdr and OpenEXR, in one process, timed by
// Google Benchmark (run with --benchmark_enable_random_interleaving, so the repetitions of every
// peer mix and the load of other jobs spreads over all of them).
//
//   radiance-bench [--benchmark_... flags] MANIFEST.json
//
// The manifest (manifest.hpp; tests/bench/bench.py writes it) names the inputs. In order: the
// manifest's tasks make their files, the OpenEXR references are written, every call is checked
// once (checks.hpp), the tasks' and checks' results go to the manifest's results file, and then the
// benchmarks run (timed.hpp).
#include <OpenImageIO/imageio.h>
#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>
#include <regex>

#include "checks.hpp"
#include "layer_calls.hpp"
#include "prepare.hpp"
#include "timed.hpp"

namespace {

using bench::Input;
using bench::Manifest;
using bench::Peer;

std::string oiio_version() {
    const int v = OIIO::openimageio_version();
    return std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." +
           std::to_string(v % 100);
}

// Whether --benchmark_filter selects the named benchmark (Google Benchmark's rule: a regular
// expression searched for in the name, or with a leading '-', one that must not be found), so that
// a filtered run checks only what it times.
bool selected(const std::string& name) {
    std::string filter = benchmark::GetBenchmarkFilter();
    const bool negative = !filter.empty() && filter[0] == '-';
    if (negative) filter.erase(0, 1);
    if (filter.empty() || filter == "." || filter == "all") return !negative;
    return std::regex_search(name, std::regex(filter)) != negative;
}

// Returns what stopped the checks (an input's exact values cannot be read), or "".
std::string run_checks(const Manifest& manifest, nlohmann::json* out) {
    nlohmann::json& results = *out = nlohmann::json::object();
    for (const Input& input : manifest.inputs) {
        std::fprintf(stderr, "radiance-bench: checking %s\n", input.name.c_str());
        bench::FloatImage exact;
        if (std::string e = bench::load_raw_rgb(input.exact, input.width, input.height, &exact);
            !e.empty())
            return e;
        // One check, when the manifest and the filter want that peer at that thread count.
        const auto check = [&](const char* op, const Peer& peer, int threads, auto run) {
            const std::string name = bench::benchmark_name(op, input, peer.key, threads);
            if (manifest.wants(peer.key) && (!peer.one_thread || threads == 1) && selected(name))
                results[name] = run();
        };
        for (const int t : manifest.threads) {
            bench::use_oiio_threads(t);
            for (const Peer& p : bench::decode_peers(input.openexr))
                check("decode", p, t,
                      [&] { return bench::check_decode(manifest, input, p, t, exact); });
            for (const Peer& p : bench::encode_peers(input.openexr))
                check("encode", p, t,
                      [&] { return bench::check_encode(manifest, input, p, t, exact); });
            for (const Peer& p : bench::open_close_peers())
                check("open", p, t, [&] { return bench::check_open_close(input, p, t); });
        }
        for (const auto& [key, outputs] : input.processes) {
            Peer process;  // a whole program, judged by its outputs
            process.key = key;
            if (!outputs.decoded.empty())
                check("decode", process, 1,
                      [&] { return bench::check_process_decode(input, outputs.decoded, exact); });
            if (!outputs.encoded.empty())
                check("encode", process, 1,
                      [&] { return bench::check_process_encode(input, outputs.encoded, exact); });
        }
    }
    for (const bench::Layer& layer : manifest.layers) {
        std::fprintf(stderr, "radiance-bench: checking %s\n", layer.name.c_str());
        std::vector<float> exact;
        if (std::string e = bench::load_layer_floats(layer.exact, layer, &exact); !e.empty())
            return e;
        const auto check = [&](const std::string& name, auto run) {
            if (selected(name)) results[name] = run();
        };
        if (manifest.wants("lib")) {
            for (const int t : manifest.threads)
                check("decode/" + layer.name + "/lib/threads:" + std::to_string(t),
                      [&] { return bench::check_layer_decode(layer, t, exact); });
            check("encode/" + layer.name + "/lib/threads:1",
                  [&] { return bench::check_layer_encode(manifest, layer, exact); });
        }
        for (const auto& [key, outputs] : layer.processes) {
            if (!outputs.decoded.empty())
                check("decode/" + layer.name + "/" + key + "/threads:1",
                      [&] { return bench::check_layer_process_decode(layer, outputs.decoded); });
            if (!outputs.encoded.empty())
                check("encode/" + layer.name + "/" + key + "/threads:1",
                      [&] { return bench::check_layer_process_encode(layer, outputs.encoded); });
        }
    }
    return "";
}

int fail(const std::string& error) {
    std::fprintf(stderr, "radiance-bench: %s\n", error.c_str());
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (argc != 2) {
        std::fprintf(stderr, "usage: radiance-bench [--benchmark_... flags] MANIFEST.json\n");
        return 2;
    }
    Manifest manifest;
    if (std::string e = bench::read_manifest(argv[1], &manifest); !e.empty()) return fail(e);

    nlohmann::json results = {{"oiio_version", oiio_version()}, {"tasks", nlohmann::json::array()}};
    for (const bench::Task& task : manifest.tasks)
        results["tasks"].push_back(bench::run_task(task));
    if (std::string e = bench::make_openexr_references(manifest); !e.empty()) return fail(e);
    if (manifest.checks)
        if (std::string e = run_checks(manifest, &results["checks"]); !e.empty()) return fail(e);
    std::ofstream(manifest.results) << results.dump(1) << "\n";
    if (manifest.inputs.empty() && manifest.layers.empty()) return 0;

    if (std::string e =
            bench::register_benchmarks(manifest, results.value("checks", nlohmann::json{}));
        !e.empty())
        return fail(e);
    benchmark::AddCustomContext("oiio_version", oiio_version());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
