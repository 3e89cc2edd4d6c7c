// SPDX-License-Identifier: Apache-2.0
// Radiance's object type table (otypes.h) and the scene-wide lookups built on it.
#include <cstring>

#include "radiance/scene.hpp"

namespace radiance {

namespace {

// Indexed by ObjectType; the order of Radiance 6.0's table, which frozen octrees store.
constexpr const char* kTypeNames[kObjectTypeCount] = {
    "polygon",   "cone",       "sphere",     "texfunc",    "ring",       "cylinder",  "instance",
    "cup",       "bubble",     "tube",       "mesh",       "alias",      "plastic",   "metal",
    "glass",     "trans",      "dielectric", "plastic2",   "metal2",     "trans2",    "interface",
    "plasfunc",  "metfunc",    "brightfunc", "brightdata", "brighttext", "colorpict", "glow",
    "source",    "light",      "illum",      "spotlight",  "mist",       "mirror",    "transfunc",
    "BRTDfunc",  "BSDF",       "aBSDF",      "WGMDfunc",   "plasdata",   "metdata",   "transdata",
    "colorfunc", "antimatter", "colordata",  "colortext",  "texdata",    "mixfunc",   "mixdata",
    "mixtext",   "mixpict",    "prism1",     "prism2",     "ashik2",     "spectrum",  "specfile",
    "specfunc",  "specdata",   "specpict",
};

}  // namespace

const char* object_type_name(ObjectType type) {
    const auto index = static_cast<int>(type);
    return index < kObjectTypeCount ? kTypeNames[index] : "unknown";
}

bool find_object_type(const std::string& name, ObjectType* out) {
    for (int i = 0; i < kObjectTypeCount; ++i) {
        if (name == kTypeNames[i]) {
            *out = static_cast<ObjectType>(i);
            return true;
        }
    }
    return false;
}

bool is_surface(ObjectType type) {
    switch (type) {
        case ObjectType::Polygon:
        case ObjectType::Cone:
        case ObjectType::Sphere:
        case ObjectType::Ring:
        case ObjectType::Cylinder:
        case ObjectType::Cup:
        case ObjectType::Bubble:
        case ObjectType::Tube:
        case ObjectType::Source: return true;
        default: return false;
    }
}

bool is_volume(ObjectType type) { return type == ObjectType::Instance || type == ObjectType::Mesh; }

bool is_modifier(ObjectType type) { return !is_surface(type) && !is_volume(type); }

ObjectIndex Scene::find_modifier(const std::string& name, ObjectIndex before) const {
    if (before > static_cast<ObjectIndex>(objects.size()))
        before = static_cast<ObjectIndex>(objects.size());
    for (ObjectIndex i = before; i-- > 0;) {
        const SceneObject& object = objects[static_cast<size_t>(i)];
        if (is_modifier(object.type) && object.name == name) return i;
    }
    return kVoidObject;
}

Status modifier_chain(const Scene& scene, ObjectIndex object, std::vector<ObjectIndex>* chain) {
    chain->clear();
    const auto count = static_cast<ObjectIndex>(scene.objects.size());
    if (object < 0 || object >= count)
        return Status::failure(ErrorKind::InvalidArgument, "object index out of range")
            .at_node(object);
    // Each step moves to a modifier; more steps than objects means the chain loops.
    ObjectIndex current = scene.objects[static_cast<size_t>(object)].modifier;
    for (ObjectIndex steps = 0; current != kVoidObject; ++steps) {
        if (current < 0 || current >= count || steps > count)
            return Status::failure(ErrorKind::BadScene, current < 0 || current >= count
                                                            ? "modifier index out of range"
                                                            : "modifier chain does not end")
                .at_node(object);
        chain->push_back(current);
        const SceneObject& modifier = scene.objects[static_cast<size_t>(current)];
        if (modifier.type == ObjectType::Alias && !modifier.string_args.empty()) {
            const ObjectIndex target = scene.find_modifier(modifier.string_args[0], current);
            if (target == kVoidObject)
                return Status::failure(ErrorKind::BadScene,
                                       "alias target \"" + modifier.string_args[0] + "\" not found")
                    .at_node(current);
            chain->push_back(target);
        }
        current = modifier.modifier;
    }
    return Status();
}

}  // namespace radiance
