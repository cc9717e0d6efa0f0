// A glTF model written back with our tangent frames (glTF 2.0 §3.7.2.1 TANGENT, §4.4 GLB): every drawn
// primitive's attributes rebuilt from the Mesh loadGltf converts, TANGENT made by buildMikkTSpaceFrames
// (MikkTSpace's frames, per triangle the lecture's UVW^-1 x TriM; DESIGN.md "MikkTSpace is the contract
// for glTF"), so that any viewer draws the frames normal maps are baked against.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace wrinkle::io {

struct TangentRewriteReport {
    std::size_t primitives = 0;     // drawn primitives rewritten
    std::size_t verticesBefore = 0; // their POSITION counts in the input file
    std::size_t verticesAfter = 0;  // their vertex counts as written
    std::size_t splitVertices = 0;  // of which added by the builder where uv handedness changes
    std::size_t withoutUvs = 0;     // primitives without TEXCOORD: written without TANGENT
    std::vector<std::string> warnings; // one line each (the loader's, and what the rewrite dropped)
};

// Reads `input` (.gltf or .glb), rewrites each drawn primitive as POSITION, NORMAL, TEXCOORD_0, TANGENT
// (vec4, w = +-1) and u32 TRIANGLES indices, and writes `output`: .glb as one binary chunk, .gltf with its
// buffer embedded as a data URI. All buffers are merged into one and every image is carried into it, so
// the output stands alone in any folder. Materials, textures, nodes, cameras, animations and skins are kept;
// the rebuilt primitives lose attributes the Mesh does not carry (COLOR_n, JOINTS_n, WEIGHTS_n, other
// TEXCOORD_n) and their morph targets, each said in a warning. The file is written to a temporary file in
// the output's folder and renamed into place. Throws wrinkle::Error("<path>: <reason>").
TangentRewriteReport writeGltfWithTangents(const std::filesystem::path& input, const std::filesystem::path& output);

} // namespace wrinkle::io
