// SPDX-License-Identifier: Apache-2.0
// read_octree: the header, magic, cube, file list and count, then whichever of the tree and the
// scene the load flags ask for.
#include <charconv>
#include <cmath>
#include <memory>
#include <string>

#include "frozen_scene_reader.hpp"
#include "octree_input.hpp"
#include "radiance/octree.hpp"
#include "tree_reader.hpp"

namespace radiance {

namespace {

// The cube strings are written with %.12g; anything that is not a finite number is damage.
Status parse_cube_value(detail::OctreeInput& input, const std::string& text, int64_t at,
                        double* out) {
    const char* first = text.c_str();
    const char* last = first + text.size();
    if (first != last && *first == '+') ++first;
    const auto parsed = std::from_chars(first, last, *out);
    if (parsed.ec != std::errc() || parsed.ptr != last || !std::isfinite(*out))
        return input.damaged("bad cube value \"" + text + "\"", at);
    return Status();
}

Status read_cube(detail::OctreeInput& input, bool parse, Octree* octree) {
    for (int i = 0; i < 4; ++i) {
        const int64_t at = input.offset();
        std::string& text = octree->cube_text[static_cast<size_t>(i)];
        RADIANCE_TRY(input.read_string("cube", &text));
        if (!parse) continue;
        double value = 0;
        RADIANCE_TRY(parse_cube_value(input, text, at, &value));
        if (i < 3) octree->cube.origin[static_cast<size_t>(i)] = value;
        else if (value < 0) return input.damaged("negative cube size \"" + text + "\"", at);
        else octree->cube.size = value;
    }
    return Status();
}

// The scene files of a normal octree, with Radiance's consistency checks.
Status load_scene_files(const std::vector<std::string>& files, const OctreeReadOptions& options,
                        int64_t count_offset, detail::OctreeInput& input, Octree* octree) {
    // A problem inside a scene file names that file; one with no place of its own (a refused
    // command) names the octree.
    for (const std::string& file : files)
        RADIANCE_TRY(read_scene_file(file, options.scene_text, &octree->scene)
                         .in_source(input.cursor().name()));
    const auto loaded = static_cast<int64_t>(octree->scene.objects.size());
    if (loaded != octree->object_count)
        return input.damaged("bad object count; octree stale? (the octree says " +
                                 std::to_string(octree->object_count) + ", its scene files hold " +
                                 std::to_string(loaded) + ")",
                             count_offset);
    return Status();
}

// Sets hold surfaces and volumes only; a modifier in one means the scene changed since.
Status check_sets_hold_geometry(const Octree& octree, detail::OctreeInput& input) {
    for (ObjectIndex member : octree.sets.members) {
        const SceneObject& object = octree.scene.objects[static_cast<size_t>(member)];
        if (is_modifier(object.type))
            return input
                .damaged("modifier in tree; octree stale? (object " + std::to_string(member) +
                             " \"" + object.name + "\" is a " + object_type_name(object.type) + ")",
                         -1)
                .at_node(member);
    }
    return Status();
}

Status read_octree_from(const ByteSource& source, const OctreeReadOptions& options, Octree* out) {
    Octree octree;
    const unsigned load = options.load;
    int64_t offset = 0;
    RADIANCE_TRY(read_info_header(source, 0, &octree.header, &offset).in_source(source.name()));
    if (octree.header.has_format() && octree.header.format() != kOctreeFormat)
        return Status::failure(ErrorKind::BadFormat,
                               "not an octree (FORMAT=" + octree.header.format() + ")")
            .at_offset(0)
            .in_source(source.name());
    if (!(load & kOctreeInfo)) octree.header = InfoHeader();

    detail::OctreeInput input(source, offset, options.max_string_bytes);
    int64_t magic = 0;
    RADIANCE_TRY(input.read_int(2, "magic number", &magic));
    octree.object_size = static_cast<int>(magic - kOctreeMagicBase);
    if (octree.object_size < 1 || octree.object_size > kOctreeMaxObjectSize)
        return input.damaged(
            "incompatible octree format (magic number " + std::to_string(magic) + ")", offset);
    input.object_size = octree.object_size;

    RADIANCE_TRY(read_cube(input, (load & kOctreeBounds) != 0, &octree));
    std::vector<std::string> files;
    for (;;) {
        std::string name;
        RADIANCE_TRY(input.read_string("scene file list", &name));
        if (name.empty()) break;
        files.push_back(std::move(name));
    }
    octree.file_count = static_cast<int64_t>(files.size());
    const int64_t count_offset = input.offset();
    RADIANCE_TRY(input.read_object("object count", &octree.object_count));
    if (octree.object_count < 0)
        return input.damaged("bad object count " + std::to_string(octree.object_count),
                             count_offset);

    const bool want_scene = (load & kOctreeScene) != 0;
    const bool build = (load & kOctreeTree) != 0;
    if (build || (load & kOctreeTreeStats) || (want_scene && octree.frozen())) {
        RADIANCE_TRY(
            detail::read_tree(input, octree.object_count, options.max_depth, build, &octree));
        octree.has_tree = build;
    }
    if (want_scene) {
        if (octree.frozen())
            RADIANCE_TRY(detail::read_frozen_scene(input, octree.object_count, &octree));
        else RADIANCE_TRY(load_scene_files(files, options, count_offset, input, &octree));
        octree.has_scene = true;
        if (octree.has_tree) RADIANCE_TRY(check_sets_hold_geometry(octree, input));
    }
    if (load & kOctreeFiles) octree.files = std::move(files);
    octree.loaded = load;
    *out = std::move(octree);
    return Status();
}

}  // namespace

bool OctreeCube::contains(const std::array<double, 3>& point) const {
    for (size_t i = 0; i < 3; ++i)
        if (!(point[i] >= origin[i] && point[i] < origin[i] + size)) return false;
    return true;
}

Status read_octree(const ByteSource& source, const OctreeReadOptions& options, Octree* out) {
    Status status = read_octree_from(source, options, out);
    if (status.ok()) return status;
    return explain_failure(FileKind::Octree, source, 0, std::move(status));
}

Status read_octree_file(const std::string& path, const OctreeReadOptions& options, Octree* out) {
    std::unique_ptr<ByteSource> source;
    RADIANCE_TRY(open_file_source(path, &source));
    return read_octree(*source, options, out);
}

}  // namespace radiance
