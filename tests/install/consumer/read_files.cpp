// SPDX-License-Identifier: Apache-2.0
// A program outside the project that uses the library only through its installed headers:
// read_files PICTURE OCTREE prints what it read, for check_consumers.py to compare with what
// Radiance's own tools say about the same files.
#include <cstdio>
#include <memory>
#include <vector>

#include "radiance/octree.hpp"
#include "radiance/picture_reader.hpp"
#include "radiance/version.hpp"

namespace {

int failed(const radiance::Status& s) {
    std::fprintf(stderr, "read_files: %s\n", s.describe().c_str());
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: read_files PICTURE OCTREE\n");
        return 2;
    }
    // The headers' version and the library's, which must agree for a program built here.
    std::printf("version %s %s\n", RADIANCE_VERSION_STRING, radiance::version());

    std::unique_ptr<radiance::PictureReader> picture;
    radiance::Status s = radiance::PictureReader::open_file(argv[1], {}, &picture);
    if (!s) return failed(s);
    const int length = picture->scanline_length(), count = picture->scanline_count();
    const int channels = picture->channels();
    std::vector<float> pixels(size_t(length) * count * channels);
    s = picture->read_scanlines(0, count, pixels.data());
    if (!s) return failed(s);
    std::printf("picture %d %d %d\n", length, count, channels);
    for (size_t i = 0; i < pixels.size(); i += channels) {
        for (int c = 0; c < channels; ++c) std::printf(c ? " %.9g" : "%.9g", pixels[i + c]);
        std::printf("\n");
    }

    radiance::Octree octree;
    s = radiance::read_octree_file(argv[2], {}, &octree);
    if (!s) return failed(s);
    std::printf("octree %lld %s %.17g %.17g %.17g %.17g\n",
                static_cast<long long>(octree.object_count), octree.frozen() ? "frozen" : "normal",
                octree.cube.origin[0], octree.cube.origin[1], octree.cube.origin[2],
                octree.cube.size);
    for (const radiance::SceneObject& object : octree.scene.objects)
        std::printf("object %s %s\n", radiance::object_type_name(object.type), object.name.c_str());
    return 0;
}
