// Per-vertex tangent frames (DESIGN.md "Per-vertex frame"; weighting and splitting as MikkTSpace does).
// One pass over the triangles (corner_accumulation.h) sums each corner into its vertex's w = +1 or w = -1
// sum and marks which of the two a vertex received; a pass over the vertices orthonormalises and splits
// the vertices that got both. Flat arrays only: this runs on million-vertex meshes at load time.
#include "core/tangent_frames.h"

#include "core/corner_accumulation.h"
#include "core/cpu_features.h"
#include "core/error.h"
#include "core/simd_lanes.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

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

// writeTangent for vertices [0, end) W at a time, where the w = +1 frame (or, for a vertex with no w = +1
// corner, the w = -1 one) is written; the same operations in the same order, so the same bits. Lanes
// needing the fallback go through writeTangent itself. Returns how many vertices it did, a multiple of W.
template <int W>
WRINKLE_LANE_INLINE std::size_t writeTangentsInLanes(Mesh& mesh, const CornerSums& acc, std::size_t end,
                                                     std::size_t& fallbacks) {
    using namespace lanes;
    using F = typename Lanes<W>::F;
    using I = typename Lanes<W>::I;
    const bool anyLeft = !acc.leftHanded.empty();
    auto rows = [](const auto* items, std::size_t first, std::size_t offset, F(&out)[4]) {
        F in[4];
        for (int i = 0; i < 4; ++i) {
            const char* at[W / 4];
            for (int q = 0; q < W / 4; ++q)
                at[q] = reinterpret_cast<const char*>(items + first + std::size_t(i + 4 * q)) + offset;
            in[i] = loadQuarters<W>(at);
        }
        transposeQuads<W>(in, out);
    };
    std::size_t v = 0;
    for (; v + W <= end; v += W) {
        F head[4], tail[4], sum[4];
        rows(mesh.vertices.data(), v, 0, head);  // head[3] = normal.x
        rows(mesh.vertices.data(), v, 16, tail); // tail[0], tail[1] = normal.y, normal.z
        rows(acc.rightHanded.data(), v, 0, sum);
        F w = F{} + 1.0f;
        if (anyLeft) { // a vertex with no w = +1 corner but some w = -1 one takes the w = -1 frame
            F left[4];
            rows(acc.leftHanded.data(), v, 0, left);
            I onlyLeft = (sum[3] == 0.0f) & (left[3] > 0.0f);
            for (int a = 0; a < 3; ++a)
                sum[a] = select(onlyLeft, left[a], sum[a]);
            w = select(onlyLeft, F{} - 1.0f, w);
        }
        const F n[3] = {head[3], tail[0], tail[1]};
        F n2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
        F along = n[0] * sum[0] + n[1] * sum[1] + n[2] * sum[2];
        F t[3] = {sum[0] * n2 - n[0] * along, sum[1] * n2 - n[1] * along, sum[2] * n2 - n[2] * along};
        F t2 = t[0] * t[0] + t[1] * t[1] + t[2] * t[2];
        F sum2 = sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2];
        I usable = (t2 > 1e-10f * sum2 * n2 * n2) & (t2 > 1e-30f);
        F inverse;
        for (int l = 0; l < W; ++l)
            inverse[l] = 1.0f / std::sqrt(t2[l]);
        const F frame[4] = {t[0] * inverse, t[1] * inverse, t[2] * inverse, w};
        Float4 tangents[W];
        transposeToFours<W>(frame, tangents);
        for (int l = 0; l < W; ++l) {
            Vertex& vertex = mesh.vertices[v + std::size_t(l)];
            if (usable[l] != 0) {
                std::memcpy(&vertex.tangent, &tangents[l], sizeof vertex.tangent);
            } else {
                glm::vec3 s{sum[0][l], sum[1][l], sum[2][l]};
                fallbacks += writeTangent(vertex, s, w[l]) ? 1 : 0;
            }
        }
    }
    return v;
}

std::size_t writeTangentsFourLanes(Mesh& mesh, const CornerSums& acc, std::size_t end,
                                   std::size_t& fallbacks) {
    return writeTangentsInLanes<4>(mesh, acc, end, fallbacks);
}
#if WRINKLE_X86_DISPATCH
[[gnu::target("avx2")]] std::size_t writeTangentsEightLanes(Mesh& mesh, const CornerSums& acc,
                                                            std::size_t end, std::size_t& fallbacks) {
    return writeTangentsInLanes<8>(mesh, acc, end, fallbacks);
}
#endif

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
        acc = accumulateCorners(mesh, options.uvOrigin == UvOrigin::BottomLeft,
                                options.widestSimd ? CornerLanes::Eight : CornerLanes::Four);
    } else { // no uvs: nothing defines a tangent, every vertex gets the fallback
        acc.rightHanded = ZeroedArray<CornerSum>(mesh.vertices.size());
        acc.degenerateTriangles = mesh.triangleCount();
    }
    stats.degenerateTriangles = acc.degenerateTriangles;

    const std::size_t originalCount = mesh.vertices.size();
    const bool anyLeftHanded = !acc.leftHanded.empty();
    if (anyLeftHanded) stats.splitVertices = splitMixedVertices(mesh, acc, stats.fallbackVertices);
    std::size_t v = 0;
#if WRINKLE_X86_DISPATCH
    if (options.widestSimd && cpuHasAvx2())
        v = writeTangentsEightLanes(mesh, acc, originalCount, stats.fallbackVertices);
#endif
    if (v == 0)
        v = writeTangentsFourLanes(mesh, acc, originalCount, stats.fallbackVertices); // no AVX2 pass ran
    for (; v < originalCount; ++v) {
        // A split vertex keeps its w = +1 corners; only a vertex with no w = +1 corner gets the w = -1 frame.
        bool onlyLeft = anyLeftHanded && acc.rightHanded[v].w == 0.0f && acc.leftHanded[v].w > 0.0f;
        glm::vec3 sum = onlyLeft ? acc.leftHanded[v] : acc.rightHanded[v];
        stats.fallbackVertices += writeTangent(mesh.vertices[v], sum, onlyLeft ? -1.0f : 1.0f) ? 1 : 0;
    }
    mesh.hasTangents = true;
    return stats;
}

} // namespace wrinkle
