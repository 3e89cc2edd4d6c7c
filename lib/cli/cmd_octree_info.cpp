// SPDX-License-Identifier: Apache-2.0
// radiance-io info FILE.oct: what an octree holds, read without building its tree (the tree is
// scanned for its statistics; a frozen octree's scene data is read for the counts by type).
#include <cstdio>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "radiance/octree.hpp"

namespace radiance::cli {
namespace {

using TypeCounts = std::map<std::string, long long>;

TypeCounts count_types(const Scene& scene) {
    TypeCounts counts;
    for (const SceneObject& object : scene.objects) ++counts[object_type_name(object.type)];
    return counts;
}

Json octree_json(const std::string& path, const Octree& oct) {
    const OctreeStats& st = oct.stats;
    // Set sizes are numbers; JSON object keys are strings.
    Json set_sizes = Json::object();
    for (const auto& [size, count] : st.set_sizes) set_sizes[std::to_string(size)] = count;
    Json j = {{"file", path},
              {"format", kOctreeFormat},
              {"objects", oct.object_count},
              {"frozen", oct.frozen()},
              {"object_size", oct.object_size},
              {"cube", {oct.cube.origin[0], oct.cube.origin[1], oct.cube.origin[2], oct.cube.size}},
              {"cube_text", oct.cube_text},
              {"files", oct.files},
              {"nodes", st.tree_nodes + st.leaves + st.empty_nodes},
              {"tree_nodes", st.tree_nodes},
              {"leaves", st.leaves},
              {"empty", st.empty_nodes},
              {"depth", st.depth},
              {"set_members", st.set_members},
              {"set_sizes", set_sizes}};
    if (oct.has_scene) {
        j["types"] = count_types(oct.scene);
        j["scene_data"] = !oct.scene_data_absent;
    } else {
        j["types"] = nullptr;
    }
    j["lines"] = oct.header.lines();
    j["warnings"] = oct.scene.warnings;
    return j;
}

void print_octree(const std::string& path, const Octree& oct) {
    const OctreeStats& st = oct.stats;
    std::printf("%s:\n", path.c_str());
    std::printf("  format       %s (object size %d)\n", kOctreeFormat, oct.object_size);
    std::printf("  cube         %s %s %s  size %s\n", oct.cube_text[0].c_str(),
                oct.cube_text[1].c_str(), oct.cube_text[2].c_str(), oct.cube_text[3].c_str());
    std::printf("  objects      %lld\n", static_cast<long long>(oct.object_count));
    std::printf("  frozen       %s\n", oct.frozen() ? "yes" : "no");
    for (const std::string& file : oct.files) std::printf("  file         %s\n", file.c_str());
    std::printf("  tree         %llu nodes: %llu interior, %llu leaves, %llu empty; depth %d\n",
                static_cast<unsigned long long>(st.tree_nodes + st.leaves + st.empty_nodes),
                static_cast<unsigned long long>(st.tree_nodes),
                static_cast<unsigned long long>(st.leaves),
                static_cast<unsigned long long>(st.empty_nodes), st.depth);
    std::printf("  set sizes   ");
    for (const auto& [size, count] : st.set_sizes)
        std::printf(" %llu:%llu", static_cast<unsigned long long>(size),
                    static_cast<unsigned long long>(count));
    std::printf("\n");
    if (oct.has_scene) {
        std::printf("  types       ");
        for (const auto& [type, count] : count_types(oct.scene))
            std::printf(" %s:%lld", type.c_str(), count);
        std::printf("\n");
    }
    if (!oct.header.lines().empty()) {
        std::printf("  history\n");
        for (const std::string& line : oct.header.lines()) std::printf("    %s\n", line.c_str());
    }
    for (const std::string& w : oct.scene.warnings) std::printf("  warning      %s\n", w.c_str());
}

}  // namespace

int run_octree_info(const std::string& path, bool json) {
    // Never the scene files of a normal octree (info runs no commands and opens nothing else);
    // the binary scene of a frozen one is part of the file.
    OctreeReadOptions options;
    options.load = kOctreeInfo | kOctreeBounds | kOctreeFiles | kOctreeTreeStats;
    Octree oct;
    Status status = read_octree_file(path, options, &oct);
    if (status.ok() && oct.frozen()) {
        options.load |= kOctreeScene;
        status = read_octree_file(path, options, &oct);
    }
    if (!status.ok()) return fail(status.describe());
    if (json) print_json(octree_json(path, oct));
    else print_octree(path, oct);
    return kExitOk;
}

}  // namespace radiance::cli
