// SPDX-License-Identifier: Apache-2.0
// radiance-io octree-copy IN OUT [--frozen] [--prune]: read an octree and write it again as oconv
// would. A normal octree stays normal unless --frozen, which reads its scene files the way oconv -f
// does (relative to the current directory), running any "!command" they hold: the user named the
// scene. A frozen one stays frozen.
#include <unistd.h>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "radiance/octree.hpp"
#include "radiance/octree_writer.hpp"

namespace radiance::cli {
namespace {

// Write to a temporary name beside OUT and rename it over OUT, so OUT is never half written and
// copying a file onto itself does not truncate what is still being read.
Status write_atomically(const Octree& oct, const OctreeWriteOptions& options,
                        const std::string& out_path) {
    const std::string temporary = out_path + ".tmp" + std::to_string(getpid());
    std::unique_ptr<ByteSink> sink;
    RADIANCE_TRY(open_file_sink(temporary, &sink));
    Status status = write_octree(oct, *sink, options);
    sink.reset();
    if (status.ok() && std::rename(temporary.c_str(), out_path.c_str()) != 0)
        status = Status::failure(ErrorKind::Io, "cannot rename the output into place")
                     .in_source(out_path);
    if (!status.ok()) std::remove(temporary.c_str());
    return status;
}

struct CopyArgs {
    std::string in_path, out_path;
    bool freeze = false, prune = false;
};

int octree_copy(const CopyArgs& a, const Args& words) {
    OctreeReadOptions options;
    options.load = kOctreeCheck;
    Octree oct;
    Status status = read_octree_file(a.in_path, options, &oct);
    if (!status.ok()) return fail(status.describe());
    const bool frozen_out = a.freeze || oct.frozen();
    if (a.prune && !frozen_out)
        return usage_error("octree-copy", "--prune applies to frozen output (add --frozen)");

    options.load = frozen_out ? kOctreeAll : kOctreeAll & ~kOctreeScene;
    options.scene_text.run_command = shell_command_runner();
    status = read_octree_file(a.in_path, options, &oct);
    if (!status.ok()) return fail(status.describe());
    if (a.prune) {
        PruneResult pruned;
        status = prune_octree(&oct, &pruned);
        if (!status.ok()) return fail(status.describe());
        std::fprintf(stderr, "radiance-io octree-copy: pruned %lld unused modifiers and aliases\n",
                     static_cast<long long>(pruned.removed));
    }

    // Record this step in the header, as Radiance's programs do.
    std::string command = "radiance-io octree-copy";
    for (const std::string& w : words) command += " " + w;
    oct.header.add_line(command);

    // Frozen output always gets its scene data, even for oconv's empty octree, which has none:
    // oconv -i writes it too.
    OctreeWriteOptions write_options;
    write_options.store = frozen_out ? kOctreeFrozenStore : kOctreeAll;
    status = write_atomically(oct, write_options, a.out_path);
    if (!status.ok()) return fail(status.describe());
    return kExitOk;
}

}  // namespace

Command octree_copy_command(CLI::App& program) {
    auto a = std::make_shared<CopyArgs>();
    CLI::App* cmd = program.add_subcommand(
        "octree-copy",
        "Copy an octree as oconv writes it; --frozen embeds its scene, --prune "
        "drops unused modifiers.");
    cmd->add_option("IN.oct", a->in_path, "The octree to read")->required();
    cmd->add_option("OUT.oct", a->out_path,
                    "The octree to write (replaced whole, never half "
                    "written)")
        ->required();
    cmd->add_flag("--frozen", a->freeze,
                  "Embed the scene, reading its files as oconv -f does (!commands included)");
    cmd->add_flag("--prune", a->prune,
                  "Drop modifiers and aliases nothing uses (frozen output only)");
    return {cmd, [a](const Args& words) { return octree_copy(*a, words); }};
}

}  // namespace radiance::cli
