// A hand-written glTF file for material tests: the unit quad of gltf_builder.h scaled to [-1, 1]^2 in the
// z = 0 plane (the CPU oracle's TexturedQuad), facing +z, with one material and its images as PNG files.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/image.h"
#include "io/image_io.h"
#include "support/gltf_builder.h"

namespace wrinkle::test {

// Writes <dir>/<name>.gltf: material 0 is `material` as given; image i is <name>-map<i>.png, read by texture i
// (the default sampler: repeat, mipmapped).
inline std::filesystem::path writeQuadFile(const std::filesystem::path& dir, const GltfBuilder::Json& material,
                                           const std::vector<Image8>& images, const std::string& name = "quad") {
    using Json = GltfBuilder::Json;
    QuadData q;
    GltfBuilder b;
    Json attributes = {{"POSITION", b.floats(q.positions, "VEC3")}, {"NORMAL", b.floats(q.normals, "VEC3")},
                       {"TEXCOORD_0", b.floats(q.uvs, "VEC2")}};
    Json primitive = GltfBuilder::primitive(attributes, b.add(q.indices, 5125, "SCALAR"));
    primitive["material"] = 0;
    b.mesh({primitive});
    b.scene({b.node({{"mesh", 0}, {"translation", {-1.0, -1.0, 0.0}}, {"scale", {2.0, 2.0, 2.0}}})});
    b.doc()["images"] = Json::array();
    b.doc()["textures"] = Json::array();
    for (std::size_t i = 0; i < images.size(); ++i) {
        const std::string file = name + "-map" + std::to_string(i) + ".png";
        io::writeImage(dir / file, images[i]);
        b.doc()["images"].push_back({{"uri", file}});
        b.doc()["textures"].push_back({{"source", i}});
    }
    b.doc()["materials"] = Json::array({material});
    return b.write(dir, name);
}

// `wrinkle render` flags that look at the quad head-on from z = 3 (it fills most of a square image of `size`),
// followed by `extra`.
inline std::vector<std::string> quadViewArgs(const std::filesystem::path& file, const std::string& mode, int size,
                                             const std::vector<std::string>& extra = {}) {
    std::vector<std::string> argv = {"--scene", file.string(), "--mode", mode, "--size",
                                     std::to_string(size) + "x" + std::to_string(size), "--eye", "0,0,3",
                                     "--target", "0,0,0", "--fov", "40"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return argv;
}

} // namespace wrinkle::test
