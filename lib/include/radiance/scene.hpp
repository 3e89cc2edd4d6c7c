// SPDX-License-Identifier: Apache-2.0
// Radiance scene descriptions: the primitives an octree indexes, read from scene text or from the
// binary scene data of a frozen octree.
//
// Objects are numbered from 0 in reading order (every listed file in order, each file's primitives
// in text order, the output of inline commands expanded where the command stands); aliases count as
// objects. A modifier index of kVoidObject means "void".
//
// SECURITY: scene text may contain inline "!command" lines, and an octree's file list may name
// "!command" entries; Radiance runs them with the shell. This library runs a command only when the
// caller supplies a CommandRunner in SceneTextOptions::run_command (shell_command_runner() is the
// popen-based one). With the default options every command is refused with an error, so a program
// that merely loads an octree or scene never executes anything the file says.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "radiance/byte_io.hpp"
#include "radiance/status.hpp"

namespace radiance {

using ObjectIndex = int64_t;             // Radiance's OBJECT
constexpr ObjectIndex kVoidObject = -1;  // the "void" modifier

// Radiance 6.0's object types, in the order of its type table (the frozen writer's order).
enum class ObjectType : uint8_t {
    Polygon,
    Cone,
    Sphere,
    Texfunc,
    Ring,
    Cylinder,
    Instance,
    Cup,
    Bubble,
    Tube,
    Mesh,
    Alias,
    Plastic,
    Metal,
    Glass,
    Trans,
    Dielectric,
    Plastic2,
    Metal2,
    Trans2,
    Interface,
    Plasfunc,
    Metfunc,
    Brightfunc,
    Brightdata,
    Brighttext,
    Colorpict,
    Glow,
    Source,
    Light,
    Illum,
    Spotlight,
    Mist,
    Mirror,
    Transfunc,
    BRTDfunc,
    BSDF,
    aBSDF,
    WGMDfunc,
    Plasdata,
    Metdata,
    Transdata,
    Colorfunc,
    Antimatter,
    Colordata,
    Colortext,
    Texdata,
    Mixfunc,
    Mixdata,
    Mixtext,
    Mixpict,
    Prism1,
    Prism2,
    Ashik2,
    Spectrum,
    Specfile,
    Specfunc,
    Specdata,
    Specpict,
};
constexpr int kObjectTypeCount = 59;

// The type's name as scene text spells it ("polygon", "plastic", "BRTDfunc", ...); a static
// string, "unknown" for a value outside the enumeration.
const char* object_type_name(ObjectType type);
// The type with this exact (case-sensitive) name; false when there is none.
bool find_object_type(const std::string& name, ObjectType* out);
bool is_surface(ObjectType type);   // geometry that goes into octree sets (polygon, sphere, ...)
bool is_volume(ObjectType type);    // instance and mesh, which also go into sets
bool is_modifier(ObjectType type);  // everything else, alias included

// One primitive, as scene text declares it: "modifier type name", then its string, integer and
// real arguments.
struct SceneObject {
    ObjectType type = ObjectType::Polygon;
    ObjectIndex modifier = kVoidObject;  // an earlier object, or kVoidObject
    std::string name;
    std::vector<std::string> string_args;
    std::vector<int64_t> integer_args;  // scene text only; standard frozen octrees cannot hold them
    std::vector<double> real_args;
};

// The objects of a scene, numbered by their position (an octree's sets hold these numbers).
struct Scene {
    std::vector<SceneObject> objects;
    std::vector<std::string> warnings;  // e.g. an empty scene file, an unknown frozen type name

    // The last modifier named `name` among objects [0, before); kVoidObject if none. This is how
    // Radiance resolves a modifier name at the point where it is used. A backward scan: linear in
    // `before`.
    ObjectIndex find_modifier(const std::string& name, ObjectIndex before) const;
};

// Runs a shell command and collects its standard output; fails if the command cannot be run or
// exits unsuccessfully.
using CommandRunner = std::function<Status(const std::string& command, std::vector<uint8_t>* out)>;
// The runner Radiance itself uses: /bin/sh via popen, output capped at max_output bytes.
CommandRunner shell_command_runner(size_t max_output = size_t(1) << 31);

// How scene text is read.
struct SceneTextOptions {
    // Who runs inline "!command" lines and "!command" file entries; empty (the default) refuses
    // them.
    CommandRunner run_command;
    // Relative scene file names are taken relative to this folder; empty means the current folder,
    // which is what oconv and the renderers do.
    std::string base_directory;
    size_t max_word_bytes = 1 << 16;  // longer words are an error (Radiance truncates at 511)
    int max_command_nesting = 16;     // commands whose output runs further commands
};

// Parse scene text from `source`, appending its objects to *scene. Modifier names resolve against
// everything already in *scene. Errors name the source, byte offset and line.
Status read_scene_text(const ByteSource& source, const SceneTextOptions& options, Scene* scene);

// Read one scene "file" as an octree's file list names it: a path, or "!command" (run only when
// options.run_command is set; refused with an error otherwise). Errors as read_scene_text's, plus
// a file that cannot be opened and a command that fails.
Status read_scene_file(const std::string& name, const SceneTextOptions& options, Scene* scene);

// How a primitive reaches its material: the objects met walking from `object`'s modifier outward to
// void. An alias with a named target appears followed by that target (the alias stands for the
// target with the alias's own modifier, so the walk then continues from the alias's modifier); a
// pass-through alias is simply followed by its modifier, which is its target. Fails on an index out
// of range or a chain that does not end (possible only in scenes built by hand).
Status modifier_chain(const Scene& scene, ObjectIndex object, std::vector<ObjectIndex>* chain);

}  // namespace radiance
