// Triangles W at a time for the tangent builders' triangle passes (corner_accumulation.cpp,
// mikktspace_lanes.cpp): one triangle per SIMD lane, its corners' vertex indices checked and their
// position, normal and uv gathered and transposed into lanes. Internal to core.
#pragma once

#include "core/error.h"
#include "core/mesh.h"
#include "core/simd_lanes.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

namespace wrinkle::lanes {

// One group of W triangles: their corners' vertex indices and attributes, one lane per triangle.
template <int W>
struct Group {
    using F = typename Lanes<W>::F;
    const std::uint32_t* corners; // 3 W vertex indices, triangle by triangle, in the mesh or in `spare`
    std::uint32_t spare[3 * W];   // a short last group, its last triangle repeated in the unused lanes
    F position[3][3], normal[3][3], uv[3][2]; // [corner][axis]
    std::uint32_t index(int k, int lane) const { return corners[3 * lane + k]; }
};

[[noreturn]] inline void throwIndexOutOfRange(std::uint32_t index, std::size_t vertexCount) {
    throw Error("mesh index " + std::to_string(index) + " is out of range (" + std::to_string(vertexCount) +
                " vertices)");
}

// Points the group at the indices of triangles [first, first + lanes) and checks them. A short last group
// repeats its last triangle in the spare lanes, which the scatter skips.
template <int W>
WRINKLE_LANE_INLINE void loadIndices(const Mesh& mesh, std::size_t first, int lanes, Group<W>& g) {
    g.corners = mesh.indices.data() + 3 * first;
    if (lanes < W) {
        for (int i = 0; i < 3 * W; ++i)
            g.spare[i] = g.corners[i < 3 * lanes ? i : 3 * (lanes - 1) + i % 3];
        g.corners = g.spare;
    }
    std::uint32_t largest = 0;
    for (int i = 0; i < 3 * W; ++i)
        largest = largest > g.corners[i] ? largest : g.corners[i];
    if (largest >= mesh.vertices.size()) throwIndexOutOfRange(largest, mesh.vertices.size());
}

static_assert(offsetof(Vertex, position) == 0 && offsetof(Vertex, normal) == 12 && offsetof(Vertex, uv) == 24,
              "loadCorners reads position, normal and uv as the first 8 floats of a Vertex");

// Each corner's 8 floats from W vertices: 16-byte loads, 4 vertices per 128-bit half, transposed.
template <int W>
WRINKLE_LANE_INLINE void loadCorners(const Mesh& mesh, Group<W>& g) {
    using F = typename Lanes<W>::F;
    const char* base = reinterpret_cast<const char*>(mesh.vertices.data());
    for (int k = 0; k < 3; ++k) {
        F head[4], tail[4]; // floats 0-3 (position, normal.x) and 4-7 (normal.yz, uv) of each vertex
        for (int i = 0; i < 4; ++i) {
            const char* vertex[W / 4];
            for (int q = 0; q < W / 4; ++q)
                vertex[q] = base + std::size_t(g.index(k, i + 4 * q)) * sizeof(Vertex);
            head[i] = loadQuarters<W>(vertex);
            for (const char*& v : vertex)
                v += 16;
            tail[i] = loadQuarters<W>(vertex);
        }
        F columns[4];
        transposeQuads<W>(head, columns);
        for (int a = 0; a < 3; ++a)
            g.position[k][a] = columns[a];
        g.normal[k][0] = columns[3];
        transposeQuads<W>(tail, columns);
        g.normal[k][1] = columns[0], g.normal[k][2] = columns[1];
        g.uv[k][0] = columns[2], g.uv[k][1] = columns[3];
    }
}

// Calls step(group, lanes, first) for every group of W triangles [first, first + lanes), its indices
// checked and its corners loaded. `step` is a lambda marked always_inline: so inlined, its body compiles
// for the caller's target (an ordinary call would be built for the baseline).
template <int W, typename Step>
WRINKLE_LANE_INLINE void forEachTriangleGroup(const Mesh& mesh, Step&& step) {
    Group<W> group{};
    for (std::size_t first = 0; first < mesh.triangleCount(); first += W) {
        const int lanes = int(std::min<std::size_t>(mesh.triangleCount() - first, W));
        loadIndices(mesh, first, lanes, group);
        loadCorners(mesh, group);
        step(static_cast<const Group<W>&>(group), lanes, first);
    }
}

} // namespace wrinkle::lanes
