// SPDX-License-Identifier: Apache-2.0
// prune_octree: keep what the geometry needs, renumber, and rewrite the sets.
#include <string>
#include <unordered_map>
#include <vector>

#include "radiance/octree_writer.hpp"

namespace radiance {

namespace {

// Every modifier, by name, so a name met in a string argument keeps all objects it could mean.
using ModifiersByName = std::unordered_map<std::string, std::vector<ObjectIndex>>;

ModifiersByName index_modifiers(const Scene& scene) {
    ModifiersByName byname;
    for (size_t i = 0; i < scene.objects.size(); ++i)
        if (is_modifier(scene.objects[i].type))
            byname[scene.objects[i].name].push_back(static_cast<ObjectIndex>(i));
    return byname;
}

// Mark what `roots` need, following modifiers and names (a worklist, not recursion).
std::vector<bool> needed_objects(const Scene& scene) {
    const ModifiersByName byname = index_modifiers(scene);
    std::vector<bool> needed(scene.objects.size(), false);
    std::vector<ObjectIndex> work;
    auto need = [&](ObjectIndex index) {
        if (index >= 0 && static_cast<size_t>(index) < needed.size() &&
            !needed[static_cast<size_t>(index)]) {
            needed[static_cast<size_t>(index)] = true;
            work.push_back(index);
        }
    };
    for (size_t i = 0; i < scene.objects.size(); ++i)
        if (!is_modifier(scene.objects[i].type)) need(static_cast<ObjectIndex>(i));
    while (!work.empty()) {
        const SceneObject& object = scene.objects[static_cast<size_t>(work.back())];
        work.pop_back();
        need(object.modifier);
        for (const std::string& arg : object.string_args) {
            const auto found = byname.find(arg);
            if (found != byname.end())
                for (ObjectIndex named : found->second) need(named);
        }
    }
    return needed;
}

}  // namespace

Status prune_octree(Octree* octree, PruneResult* result) {
    if (!octree->has_scene || !octree->has_tree)
        return Status::failure(ErrorKind::InvalidArgument, "pruning needs the scene and the tree");
    Scene& scene = octree->scene;
    const std::vector<bool> needed = needed_objects(scene);
    std::vector<ObjectIndex> renumbered(scene.objects.size(), kVoidObject);
    ObjectIndex next = 0;
    for (size_t i = 0; i < needed.size(); ++i)
        if (needed[i]) renumbered[i] = next++;
    for (ObjectIndex member : octree->sets.members)
        if (member < 0 || static_cast<size_t>(member) >= renumbered.size() ||
            is_modifier(scene.objects[static_cast<size_t>(member)].type))
            return Status::failure(ErrorKind::BadOctree, "set member is not geometry")
                .at_node(member);
    // Geometry keeps its relative order, so the sets stay ascending.
    for (ObjectIndex& member : octree->sets.members)
        member = renumbered[static_cast<size_t>(member)];
    std::vector<SceneObject> kept;
    kept.reserve(static_cast<size_t>(next));
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        if (!needed[i]) continue;
        SceneObject& object = scene.objects[i];
        if (object.modifier >= 0 && static_cast<size_t>(object.modifier) < renumbered.size())
            object.modifier = renumbered[static_cast<size_t>(object.modifier)];
        kept.push_back(std::move(object));
    }
    result->removed = static_cast<int64_t>(scene.objects.size() - kept.size());
    scene.objects = std::move(kept);
    octree->object_count = static_cast<int64_t>(scene.objects.size());
    return Status();
}

}  // namespace radiance
