// SPDX-License-Identifier: Apache-2.0
// write_octree: oconv's writeoct and writescene, byte for byte.
#include <string>
#include <vector>

#include "octree_binary.hpp"
#include "radiance/info_header.hpp"
#include "radiance/octree_writer.hpp"

namespace radiance {

namespace {

// Buffers the output and hands it to the sink a megabyte at a time, remembering the first value
// that does not fit (after which nothing more is written).
class OctreeOutput {
public:
    OctreeOutput(ByteSink& sink, int object_size) : sink_(sink), object_size_(object_size) {}

    void bytes(const uint8_t* data, size_t n) {
        buffer_.insert(buffer_.end(), data, data + n);
        if (buffer_.size() >= kFlushBytes) flush();
    }
    void byte(int value) {
        const auto b = static_cast<uint8_t>(value);
        bytes(&b, 1);
    }
    void string(const std::string& text) {
        if (text.find('\0') != std::string::npos)
            fail("string \"" + text.substr(0, text.find('\0')) + "...\" holds a NUL byte");
        bytes(reinterpret_cast<const uint8_t*>(text.c_str()), text.size() + 1);
    }
    void integer(int64_t value, int size, const char* what) {
        if (!octree_int_fits(value, size))
            fail(std::string(what) + " " + std::to_string(value) + " does not fit " +
                 std::to_string(size) + " bytes");
        uint8_t encoded[8];
        encode_octree_int(value, size, encoded);
        bytes(encoded, static_cast<size_t>(size));
    }
    void object(int64_t value, const char* what) { integer(value, object_size_, what); }
    void real(double value) {
        uint8_t encoded[kOctreeRealBytes];
        if (!encode_octree_real(value, encoded)) {
            fail("real argument is not a finite number");
            return;
        }
        bytes(encoded, kOctreeRealBytes);
    }
    void fail(const std::string& message) {
        if (problem_.empty()) problem_ = message;
    }
    int object_size() const { return object_size_; }

    // Write what is left and report the first problem.
    Status finish() {
        flush();
        if (!problem_.empty())
            return Status::failure(ErrorKind::InvalidArgument, problem_ + " (output incomplete)")
                .in_source(sink_.name());
        RADIANCE_TRY(status_);
        return sink_.finish();
    }

private:
    static constexpr size_t kFlushBytes = 1 << 20;

    void flush() {
        if (problem_.empty() && status_.ok() && !buffer_.empty())
            status_ = sink_.write(buffer_.data(), buffer_.size());
        buffer_.clear();
    }

    ByteSink& sink_;
    int object_size_;
    std::vector<uint8_t> buffer_;
    std::string problem_;
    Status status_;
};

// Each distinct set encoded once (count, then members), since a deep tree repeats a few sets in
// millions of leaves.
class EncodedSets {
public:
    EncodedSets(const OctreeSets& sets, OctreeOutput& out) : start_{0} {
        const int size = out.object_size();
        uint8_t encoded[8];
        auto append = [&](int64_t value, const char* what) {
            if (!octree_int_fits(value, size))
                out.fail(std::string(what) + " " + std::to_string(value) + " does not fit " +
                         std::to_string(size) + " bytes");
            encode_octree_int(value, size, encoded);
            bytes_.insert(bytes_.end(), encoded, encoded + size);
        };
        for (uint32_t set = 0; set < sets.count(); ++set) {
            append(sets.size(set), "set size");
            for (uint32_t i = 0; i < sets.size(set); ++i) append(sets.begin(set)[i], "set member");
            start_.push_back(bytes_.size());
        }
    }
    void write(uint32_t set, OctreeOutput& out) const {
        out.bytes(bytes_.data() + start_[set], start_[set + 1] - start_[set]);
    }

private:
    std::vector<uint8_t> bytes_;
    std::vector<size_t> start_;
};

std::string format_cube_value(double value) { return format_number("%.12g", value); }

void write_tree(const Octree& octree, OctreeOutput& out) {
    const EncodedSets sets(octree.sets, out);
    // Pre-order with an explicit stack of nodes still to write (children pushed in reverse).
    std::vector<uint64_t> pending{0};
    while (!pending.empty()) {
        const OctreeNode node = octree.nodes[pending.back()];
        pending.pop_back();
        out.byte(static_cast<int>(node.kind()));
        if (node.kind() == OctreeNodeKind::Tree) {
            for (uint64_t k = 8; k-- > 0;) pending.push_back(node.first_child() + k);
        } else if (node.kind() == OctreeNodeKind::Leaf) {
            sets.write(node.set(), out);
        }
    }
}

void write_scene(const Scene& scene, OctreeOutput& out) {
    for (int type = 0; type < kObjectTypeCount; ++type)
        out.string(object_type_name(static_cast<ObjectType>(type)));
    out.string("");
    for (const SceneObject& object : scene.objects) {
        if (!object.integer_args.empty())
            out.fail("object \"" + object.name +
                     "\" has integer arguments, which frozen octrees "
                     "of standard Radiance builds cannot hold");
        out.byte(static_cast<int>(object.type));
        out.object(object.modifier, "modifier index");
        out.string(object.name);
        out.integer(static_cast<int64_t>(object.string_args.size()), 2, "string argument count");
        for (const std::string& arg : object.string_args) out.string(arg);
        out.integer(static_cast<int64_t>(object.real_args.size()), 2, "real argument count");
        for (double value : object.real_args) out.real(value);
    }
    out.byte(0xff);
}

}  // namespace

Status write_octree(const Octree& octree, ByteSink& sink, const OctreeWriteOptions& options) {
    const unsigned store = options.store;
    const int object_size = options.object_size ? options.object_size : octree.object_size;
    auto refuse = [&](const std::string& message) {
        return Status::failure(ErrorKind::InvalidArgument, message).in_source(sink.name());
    };
    if (object_size < 1 || object_size > 8) return refuse("object size must be 1..8");
    const bool with_bounds = (store & kOctreeBounds) != 0;
    const bool with_tree = with_bounds && (store & kOctreeTree);
    const bool with_scene = with_tree && !(store & kOctreeFiles) && (store & kOctreeScene);
    if (with_tree && !octree.has_tree) return refuse("the octree's tree was not loaded");
    if (with_bounds && (store & kOctreeFiles) &&
        static_cast<int64_t>(octree.files.size()) != octree.file_count)
        return refuse("the octree's file names were not loaded");
    if (with_scene && !octree.has_scene) return refuse("the octree's scene was not loaded");
    if (with_scene && static_cast<int64_t>(octree.scene.objects.size()) != octree.object_count)
        return refuse("scene and object count disagree");

    InfoHeader header = octree.header;
    header.set_format(kOctreeFormat);
    const std::string text = header.serialize();
    OctreeOutput out(sink, object_size);
    out.bytes(reinterpret_cast<const uint8_t*>(text.data()), text.size());
    out.integer(kOctreeMagicBase + object_size, 2, "magic number");
    if (with_bounds) {
        for (double value : octree.cube.origin) out.string(format_cube_value(value));
        out.string(format_cube_value(octree.cube.size));
        if (store & kOctreeFiles)
            for (const std::string& file : octree.files) out.string(file);
        out.string("");
        out.object(octree.object_count, "object count");
        if (with_tree) write_tree(octree, out);
        if (with_scene) write_scene(octree.scene, out);
    }
    return out.finish();
}

}  // namespace radiance
