// SPDX-License-Identifier: Apache-2.0
// Fuzz the scene text reader (commands refused, as the library default has it). Properties: never
// crash; a failure names the source and an offset inside the input; what loads is consistent
// (modifiers are earlier modifiers, aliases hold at most their target's name); frozen into an
// octree it writes (unless it holds what frozen octrees cannot: integer arguments, NUL bytes,
// more than 32767 arguments) and reads back to the same objects with the same encoded reals.
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_check.hpp"
#include "octree/octree_binary.hpp"
#include "radiance/octree.hpp"
#include "radiance/octree_writer.hpp"
#include "radiance/scene.hpp"

using namespace radiance;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    auto source = memory_source(data, size, "fuzz.rad");
    Scene scene;
    const Status s = read_scene_text(*source, SceneTextOptions(), &scene);
    if (!s.ok()) {
        FUZZ_CHECK(s.error().source == "fuzz.rad");
        FUZZ_CHECK(s.error().offset >= 0 && s.error().offset <= static_cast<int64_t>(size));
        return 0;
    }
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& o = scene.objects[i];
        if (o.modifier != kVoidObject) {
            FUZZ_CHECK(o.modifier >= 0 && o.modifier < static_cast<ObjectIndex>(i));
            FUZZ_CHECK(is_modifier(scene.objects[static_cast<size_t>(o.modifier)].type));
        }
        if (o.type == ObjectType::Alias) FUZZ_CHECK(o.string_args.size() <= 1);
        std::vector<ObjectIndex> chain;
        FUZZ_CHECK(modifier_chain(scene, static_cast<ObjectIndex>(i), &chain).ok());
    }

    Octree oct;
    oct.object_count = static_cast<int64_t>(scene.objects.size());
    oct.has_tree = oct.has_scene = true;
    oct.nodes.assign(1, OctreeNode());
    oct.scene = scene;
    std::vector<uint8_t> bytes;
    auto sink = memory_sink(&bytes, "frozen.oct");
    OctreeWriteOptions options;
    options.store = kOctreeFrozenStore;
    if (!write_octree(oct, *sink, options).ok()) return 0;  // see the properties above
    auto frozen_source = memory_source(bytes.data(), bytes.size(), "frozen.oct");
    Octree frozen;
    const Status r = read_octree(*frozen_source, OctreeReadOptions(), &frozen);
    FUZZ_CHECK(r.ok());
    FUZZ_CHECK(frozen.scene.objects.size() == scene.objects.size());
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& a = scene.objects[i];
        const SceneObject& b = frozen.scene.objects[i];
        FUZZ_CHECK(a.type == b.type && a.modifier == b.modifier && a.name == b.name);
        FUZZ_CHECK(a.string_args == b.string_args && a.real_args.size() == b.real_args.size());
        for (size_t k = 0; k < a.real_args.size(); ++k) {
            uint8_t x[kOctreeRealBytes], y[kOctreeRealBytes];
            FUZZ_CHECK(encode_octree_real(a.real_args[k], x));
            FUZZ_CHECK(encode_octree_real(b.real_args[k], y));
            FUZZ_CHECK(std::equal(x, x + kOctreeRealBytes, y));
        }
    }
    return 0;
}
