// MikkTSpace's rules vertex by vertex, for the vertices mikktspace_fans.h does not call simple (Mikkelsen
// 2008; mmikk/MikkTSpace Build4RuleGroups, GenerateTSpaces, EvalTspace, DegenEpilogue): the greedy pairing
// of edges, groups of edge-connected triangles of one orientation, "group with anything" triangles that
// take the orientation of the first group reaching them, subgroups at exactly opposite frames, and frames
// copied onto degenerate triangles. Scalar, with the reference's operations in its order, so that every
// decision falls as the reference's does. Internal to core.
#pragma once

#include "core/mesh.h"
#include "core/mikktspace_fans.h"
#include "core/mikktspace_weld.h"

#include <cstdint>
#include <span>
#include <vector>

namespace wrinkle::mikk {

// What a corner that no group reaches keeps: the reference's initial value, whatever the normal.
inline constexpr glm::vec4 kUnreachedFrame{1.0f, 0.0f, 0.0f, -1.0f};

// Where the exact frames go. Vertices of the mesh get their frame written in place; a vertex that needs
// several frames gets copies (appended in `copies`, to land after the mesh's last vertex) and its corners
// are re-pointed (`rewrites`), both applied by the caller once every vertex is done, so that the mesh the
// passes read stays as it came.
struct ExactFrames {
    std::vector<Vertex> copies;
    std::vector<std::uint32_t> copySource;                      // the mesh vertex each copy duplicates
    std::vector<std::pair<std::uint32_t, std::uint32_t>> rewrites; // (corner, new vertex index)
    std::size_t unreachedCorners = 0;                           // corners left with kUnreachedFrame
    std::size_t zeroTangents = 0;                               // frames whose sum came to nothing
};

struct ExactInput {
    Mesh& mesh; // read: positions, normals, uvs, indices; written: the tangents of the vertices framed
    const Weld& weld;
    const CornerLists& fans; // the corners of every vertex to frame (with its twins'), ascending
    std::span<std::uint8_t> triangleFlags; // mikktspace_triangle.h's flags; orientations get adopted in place
    bool vGrowsUp = false;
};

// The frames of every vertex of in.fans (each framed with its twins). Vertices whose triangles include a
// "group with anything" one are framed together, in the reference's global order (which group reaches
// such a triangle first decides its orientation for all three of its corners).
void frameExactly(const ExactInput& in, ExactFrames& out);

} // namespace wrinkle::mikk
