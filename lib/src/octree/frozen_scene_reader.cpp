// SPDX-License-Identifier: Apache-2.0
#include "frozen_scene_reader.hpp"

#include <optional>
#include <string>
#include <vector>

namespace radiance::detail {

namespace {

constexpr int kTerminator = 0xff;
constexpr size_t kMaxTypeSlots = 255;  // a type byte of 255 is the terminator

// The writer's type numbers mapped to ours by name; unknown names map to nothing.
using TypeMap = std::vector<std::optional<ObjectType>>;

Status read_type_table(OctreeInput& input, TypeMap* map, std::vector<std::string>* warnings) {
    std::string name;
    for (;;) {
        const int64_t at = input.offset();
        RADIANCE_TRY(input.read_string("type table", &name));
        if (name.empty()) return Status();
        if (map->size() >= kMaxTypeSlots)
            return input.damaged(
                "type table longer than " + std::to_string(kMaxTypeSlots) + " names", at);
        ObjectType type;
        if (find_object_type(name, &type)) {
            map->push_back(type);
        } else {
            map->push_back(std::nullopt);
            warnings->push_back("unknown object type \"" + name + "\" in type table");
        }
    }
}

Status read_count(OctreeInput& input, const char* what, int64_t object, int64_t* count) {
    const int64_t at = input.offset();
    RADIANCE_TRY(input.read_int(2, what, count).at_node(object));
    if (*count < 0) return input.damaged(std::string("negative ") + what, at).at_node(object);
    return Status();
}

Status read_record(OctreeInput& input, const TypeMap& map, int64_t index, int type_byte,
                   const Scene& scene, SceneObject* object) {
    const int64_t start = input.offset() - 1;
    if (static_cast<size_t>(type_byte) >= map.size() || !map[static_cast<size_t>(type_byte)])
        return input.damaged("reference to unknown type " + std::to_string(type_byte), start)
            .at_node(index);
    object->type = *map[static_cast<size_t>(type_byte)];
    const int64_t modifier_at = input.offset();
    RADIANCE_TRY(input.read_object("object modifier", &object->modifier).at_node(index));
    if (object->modifier != kVoidObject) {
        // A modifier is always defined before its first use, so it has a smaller index.
        if (object->modifier < 0 || object->modifier >= index)
            return input
                .damaged("modifier index " + std::to_string(object->modifier) +
                             " is not an earlier object",
                         modifier_at)
                .at_node(index);
        if (!is_modifier(scene.objects[static_cast<size_t>(object->modifier)].type))
            return input
                .damaged(
                    "modifier index " + std::to_string(object->modifier) + " is not a modifier",
                    modifier_at)
                .at_node(index);
    }
    RADIANCE_TRY(input.read_string("object name", &object->name).at_node(index));
    int64_t count = 0;
    RADIANCE_TRY(read_count(input, "string argument count", index, &count));
    for (int64_t i = 0; i < count; ++i) {
        std::string arg;
        RADIANCE_TRY(input.read_string("string argument", &arg).at_node(index));
        object->string_args.push_back(std::move(arg));
    }
    RADIANCE_TRY(read_count(input, "real argument count", index, &count));
    for (int64_t i = 0; i < count; ++i) {
        double value = 0;
        RADIANCE_TRY(input.read_real("real argument", &value).at_node(index));
        object->real_args.push_back(value);
    }
    return Status();
}

}  // namespace

Status read_frozen_scene(OctreeInput& input, int64_t object_count, Octree* octree) {
    Scene& scene = octree->scene;
    scene = Scene();
    octree->scene_data_absent = false;
    if (input.cursor().peek() < 0) {
        RADIANCE_TRY(input.cursor().status());
        if (object_count != 0) return input.truncated("scene data", input.offset());
        octree->scene_data_absent = true;
        return Status();
    }
    TypeMap map;
    RADIANCE_TRY(read_type_table(input, &map, &scene.warnings));
    for (int64_t index = 0;; ++index) {
        const int64_t at = input.offset();
        const int type_byte = input.cursor().next();
        if (type_byte < 0) {
            RADIANCE_TRY(input.cursor().status());
            // Radiance takes the end of the data for the terminator.
            if (index == object_count) return Status();
            return input.truncated("object records", at).at_node(index);
        }
        if (type_byte == kTerminator) {
            if (index == object_count) return Status();
            return input.damaged("scene data ends after " + std::to_string(index) +
                                     " objects; the octree has " + std::to_string(object_count),
                                 at);
        }
        if (index >= object_count)
            return input
                .damaged("more object records than the octree's " + std::to_string(object_count) +
                             " objects",
                         at)
                .at_node(index);
        SceneObject object;
        RADIANCE_TRY(read_record(input, map, index, type_byte, scene, &object));
        scene.objects.push_back(std::move(object));
    }
}

}  // namespace radiance::detail
