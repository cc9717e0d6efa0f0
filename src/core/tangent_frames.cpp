// Per-vertex tangent frames (DESIGN.md "Per-vertex frame"; weighting and splitting as MikkTSpace does).
// One pass over the triangles (corner_accumulation.h) sums each corner into its vertex's w = +1 or w = -1
// sum and marks which of the two a vertex received; a pass over the vertices orthonormalises and splits
// the vertices that got both. Flat arrays only: this runs on million-vertex meshes at load time.
#include "core/tangent_frames.h"

#include <cmath>
#include <cstdint>
#include <string>

#include "core/corner_accumulation.h"
#include "core/error.h"

namespace wrinkle {
namespace {

// Writes vec4(T, w): `sum` orthonormalised against the normal (Gram-Schmidt), or, when nothing usable is
// left (no contribution, a sum that cancelled out, or one along N), any unit vector perpendicular to N.
// Returns whether that fallback was needed.
bool writeTangent(Vertex& vertex, glm::vec3 sum, float w) {
    glm::vec3 n = vertex.normal;
    float n2 = glm::dot(n, n);
    glm::vec3 t = sum * n2 - n * glm::dot(n, sum); // Gram-Schmidt times |n|^2: no need to normalise n first
    float t2 = glm::dot(t, t);
    if (t2 > 1e-10f * glm::dot(sum, sum) * n2 * n2 && t2 > 1e-30f) {
        vertex.tangent = glm::vec4(t * (1.0f / std::sqrt(t2)), w);
        return false;
    }
    glm::vec3 unitNormal = n2 > 1e-30f ? n * (1.0f / std::sqrt(n2)) : glm::vec3(0.0f, 0.0f, 1.0f);
    vertex.tangent = glm::vec4(anyPerpendicular(unitNormal), w);
    return true;
}

// Appends a copy of every vertex that received both handednesses, gives it the w = -1 frame, and points
// the w = -1 corners at it. Returns the number of copies.
std::size_t splitMixedVertices(Mesh& mesh, const CornerSums& acc, std::size_t& fallbacks) {
    const std::size_t originalCount = acc.rightHanded.size();
    std::vector<std::uint32_t> copyOf(originalCount, 0); // 0: not split (no copy can have index 0)
    for (std::size_t v = 0; v < originalCount; ++v) {
        if (acc.rightHanded[v].w == 0.0f || acc.leftHanded[v].w == 0.0f) continue;
        copyOf[v] = std::uint32_t(mesh.vertices.size());
        Vertex copy = mesh.vertices[v];
        fallbacks += writeTangent(copy, acc.leftHanded[v], -1.0f) ? 1 : 0;
        mesh.vertices.push_back(copy);
    }
    const std::size_t splits = mesh.vertices.size() - originalCount;
    if (splits == 0) return 0;
    for (std::size_t t = 0; t < acc.leftCorners.size(); ++t) {
        for (std::size_t k = 0; k < 3; ++k) {
            std::uint32_t& index = mesh.indices[3 * t + k];
            if ((acc.leftCorners[t] >> k & 1u) != 0 && copyOf[index] != 0) index = copyOf[index];
        }
    }
    return splits;
}

} // namespace

glm::vec3 anyPerpendicular(glm::vec3 n) {
    float sign = std::copysign(1.0f, n.z);
    float a = -1.0f / (sign + n.z);
    float b = n.x * n.y * a;
    return {1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x};
}

TangentFrameStats buildTangentFrames(Mesh& mesh, const TangentFrameOptions& options) {
    TangentFrameStats stats;
    if (options.keepSuppliedTangents && mesh.hasTangents) {
        stats.keptSupplied = true;
        return stats;
    }
    if (mesh.indices.size() % 3 != 0)
        throw Error("mesh has " + std::to_string(mesh.indices.size()) + " indices, not a multiple of 3");
    CornerSums acc;
    if (mesh.hasUvs) {
        acc = accumulateCorners(mesh, options.uvOrigin == UvOrigin::BottomLeft);
    } else { // no uvs: nothing defines a tangent, every vertex gets the fallback
        acc.rightHanded.assign(mesh.vertices.size(), CornerSum(0.0f));
        acc.degenerateTriangles = mesh.triangleCount();
    }
    stats.degenerateTriangles = acc.degenerateTriangles;

    const std::size_t originalCount = mesh.vertices.size();
    const bool anyLeftHanded = !acc.leftHanded.empty();
    if (anyLeftHanded) stats.splitVertices = splitMixedVertices(mesh, acc, stats.fallbackVertices);
    for (std::size_t v = 0; v < originalCount; ++v) {
        // A split vertex keeps its w = +1 corners; only a vertex with no w = +1 corner gets the w = -1 frame.
        bool onlyLeft = anyLeftHanded && acc.rightHanded[v].w == 0.0f && acc.leftHanded[v].w > 0.0f;
        glm::vec3 sum = onlyLeft ? acc.leftHanded[v] : acc.rightHanded[v];
        stats.fallbackVertices += writeTangent(mesh.vertices[v], sum, onlyLeft ? -1.0f : 1.0f) ? 1 : 0;
    }
    mesh.hasTangents = true;
    return stats;
}

} // namespace wrinkle
