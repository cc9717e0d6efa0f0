// MikkTSpace frames (mikktspace.h): weld, triangle flags, fans, then every vertex framed by the reference
// rules (mikktspace_exact.h) or, where a vertex has one plain group, by the SIMD sum.
#include "core/mikktspace.h"

#include "core/error.h"
#include "core/mikktspace_exact.h"
#include "core/mikktspace_fans.h"
#include "core/mikktspace_triangle.h"
#include "core/mikktspace_weld.h"

#include <string>

namespace wrinkle {
namespace {

using namespace mikk;

void checkIndices(const Mesh& mesh) {
    if (mesh.indices.size() % 3 != 0)
        throw Error("mesh has " + std::to_string(mesh.indices.size()) + " indices, not a multiple of 3");
    for (std::uint32_t index : mesh.indices)
        if (index >= mesh.vertices.size())
            throw Error("mesh index " + std::to_string(index) + " is out of range (" +
                        std::to_string(mesh.vertices.size()) + " vertices)");
}

std::vector<std::uint8_t> triangleFlags(const Mesh& mesh, bool vGrowsUp) {
    std::vector<std::uint8_t> flags(mesh.triangleCount());
    for (std::size_t f = 0; f < flags.size(); ++f) {
        glm::vec3 p[3];
        glm::vec2 t[3];
        for (std::size_t k = 0; k < 3; ++k) {
            const Vertex& v = mesh.vertices[mesh.indices[3 * f + k]];
            p[k] = v.position, t[k] = fedUv(v.uv, vGrowsUp);
        }
        flags[f] = triangleDerivativesMikk(p, t).flags;
    }
    return flags;
}

void applyExactFrames(Mesh& mesh, ExactFrames& exact) {
    mesh.vertices.insert(mesh.vertices.end(), exact.copies.begin(), exact.copies.end());
    for (const auto& [corner, vertex] : exact.rewrites)
        mesh.indices[corner] = vertex;
}

} // namespace

MikkTSpaceStats buildMikkTSpaceFrames(Mesh& mesh, const MikkTSpaceOptions& options) {
    checkIndices(mesh);
    MikkTSpaceStats stats;
    if (!mesh.hasUvs) {
        for (Vertex& v : mesh.vertices)
            v.tangent = glm::vec4(anyPerpendicular(glm::normalize(v.normal)), 1.0f);
        mesh.hasTangents = true;
        return stats;
    }
    const bool vGrowsUp = options.uvOrigin == UvOrigin::BottomLeft;
    const Weld weld = weldIdenticalVertices(mesh, vGrowsUp);
    std::vector<std::uint8_t> flags = triangleFlags(mesh, vGrowsUp);
    for (std::uint8_t f : flags) {
        stats.degenerateTriangles += (f & kDegenerate) != 0;
        stats.groupWithAnyTriangles += (f & (kDegenerate | kGroupWithAny)) == kGroupWithAny;
    }
    const Fans fans = gatherFans(mesh, weld);
    std::vector<VertexKind> kinds = classifyVertices(mesh, weld, fans, flags);
    std::vector<std::uint32_t> exactVertices;
    for (std::size_t v = 0; v < kinds.size(); ++v) {
        if (kinds[v] == VertexKind::Unused || kinds[v] == VertexKind::Twin)
            mesh.vertices[v].tangent = glm::vec4(anyPerpendicular(glm::normalize(mesh.vertices[v].normal)), 1.0f);
        if (kinds[v] == VertexKind::Complex || (kinds[v] == VertexKind::Simple)) // TODO(fast path)
            exactVertices.push_back(std::uint32_t(v));
    }
    (void)options.exactEverywhere;
    ExactFrames exact;
    frameExactly({mesh, weld, fans, flags, vGrowsUp}, exactVertices, exact);
    stats.exactVertices = exactVertices.size();
    stats.splitVertices = exact.copies.size();
    stats.unreachedCorners = exact.unreachedCorners;
    stats.zeroTangents = exact.zeroTangents;
    applyExactFrames(mesh, exact);
    mesh.hasTangents = true;
    return stats;
}

} // namespace wrinkle
