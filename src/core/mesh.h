// The CPU mesh every front end produces and every back end consumes (DESIGN.md "Data flow").
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace wrinkle {

// One vertex exactly as the GPU vertex buffer stores it (binding 0, 48 bytes, no padding).
// tangent.xyz is T = dP/du orthonormalised against the normal; tangent.w = +-1 is the handedness
// (glTF convention: bitangent = cross(normal, tangent.xyz) * tangent.w).
struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec2 uv{0.0f};
    glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};
};
static_assert(sizeof(Vertex) == 48, "Vertex must match the GPU vertex layout");

// What a glTF primitive may carry beyond Vertex: a second texture coordinate set and COLOR_0. They travel in a
// second vertex stream (binding 1, 24 bytes) that only meshes with such data have, so the procedural scenes
// keep their 48-byte vertices, their pipelines and their shaders' inputs as they were.
struct VertexExtras {
    glm::vec2 uv1{0.0f};   // the other of TEXCOORD_0/TEXCOORD_1 a material reads (Vertex::uv holds the first)
    glm::vec4 color{1.0f}; // COLOR_0, linear RGBA (white, opaque when the primitive has none)
};
static_assert(sizeof(VertexExtras) == 24, "VertexExtras must match the GPU's second vertex stream");

// Indexed triangle list, counter-clockwise front faces (right-handed, looking from outside).
struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<VertexExtras> extras; // empty, or one per vertex
    std::vector<std::uint32_t> indices;
    bool hasUvs = true;      // false: uv is meaningless (e.g. a glTF primitive without TEXCOORD_0)
    bool hasTangents = true; // false: tangent is meaningless until buildTangentFrames() runs

    std::size_t triangleCount() const { return indices.size() / 3; }
};

} // namespace wrinkle
