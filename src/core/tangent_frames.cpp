// Per-vertex tangent frames (DESIGN.md "Per-vertex frame"; weighting and splitting as MikkTSpace does).
// One pass over the triangles accumulates each corner into its vertex's w = +1 or w = -1 sum and marks
// which of the two a vertex received; a second pass over the vertices orthonormalises and splits the
// vertices that got both. Flat arrays only: this runs on million-vertex meshes at load time.
#include "core/tangent_frames.h"

#include "core/error.h"
#include "core/tangent_space.h"

#include <cmath>
#include <cstdint>
#include <string>

namespace wrinkle {
namespace {

constexpr std::uint8_t kRightHanded = 1; // the vertex received a w = +1 corner
constexpr std::uint8_t kLeftHanded = 2;  // the vertex received a w = -1 corner
constexpr float kPi = 3.14159265358979f;

// acos within 7e-5 rad (Abramowitz & Stegun 4.4.45): the corner angles are only weights, and std::acos
// three times per triangle would cost more than everything else in the pass.
inline float approximateAcos(float x) {
    float a = glm::min(glm::abs(x), 1.0f);
    float r = std::sqrt(1.0f - a) * (1.5707288f + a * (-0.2121144f + a * (0.0742610f + a * -0.0187293f)));
    return x < 0.0f ? kPi - r : r;
}

struct Accumulation {
    std::vector<glm::vec3> rightHanded;    // per vertex: angle-weighted sum of unit T over w = +1 corners
    std::vector<glm::vec3> leftHanded;     // the same over w = -1 corners; allocated at the first one
    std::vector<std::uint8_t> groups;      // per vertex: kRightHanded | kLeftHanded bits received
    std::vector<std::uint8_t> leftCorners; // per triangle: bit c set when corner c has w = -1
    std::size_t degenerateTriangles = 0;
};

void validateIndices(const Mesh& mesh) {
    if (mesh.indices.size() % 3 != 0)
        throw Error("mesh has " + std::to_string(mesh.indices.size()) + " indices, not a multiple of 3");
    std::uint32_t largest = 0;
    for (std::uint32_t index : mesh.indices)
        largest = glm::max(largest, index);
    if (!mesh.indices.empty() && largest >= mesh.vertices.size())
        throw Error("mesh index " + std::to_string(largest) + " is out of range (" +
                    std::to_string(mesh.vertices.size()) + " vertices)");
}

Accumulation accumulateCorners(const Mesh& mesh, bool vGrowsUp) {
    const std::size_t vertexCount = mesh.vertices.size();
    const std::size_t triangleCount = mesh.triangleCount();
    Accumulation acc;
    acc.rightHanded.assign(vertexCount, glm::vec3(0.0f));
    acc.groups.assign(vertexCount, 0);
    acc.leftCorners.assign(triangleCount, 0);
    const Vertex* vertices = mesh.vertices.data();
    const std::uint32_t* indices = mesh.indices.data();

    for (std::size_t t = 0; t < triangleCount; ++t) {
        const std::uint32_t corner[3] = {indices[3 * t], indices[3 * t + 1], indices[3 * t + 2]};
        const Vertex& a = vertices[corner[0]];
        const Vertex& b = vertices[corner[1]];
        const Vertex& c = vertices[corner[2]];
        glm::vec3 e1 = b.position - a.position;
        glm::vec3 e2 = c.position - a.position;
        glm::vec3 e12 = c.position - b.position;
        glm::vec3 face = glm::cross(e1, e2);
        float l1 = glm::dot(e1, e1);
        float l2 = glm::dot(e2, e2);
        float l12 = glm::dot(e12, e12);
        // Zero area: sin of the angle at corner 0 below 1e-6 (this also rejects NaN positions).
        bool degenerate = !(glm::dot(face, face) > 1e-12f * l1 * l2) || isDegenerateUv(a.uv, b.uv, c.uv);
        TriangleDerivatives d{};
        float tangentLength2 = 0.0f;
        if (!degenerate) {
            d = triangleDerivatives(a.position, b.position, c.position, a.uv, b.uv, c.uv);
            tangentLength2 = glm::dot(d.dPdu, d.dPdu);
            degenerate = !(tangentLength2 > 0.0f) || !std::isfinite(tangentLength2);
        }
        if (degenerate) {
            ++acc.degenerateTriangles;
            continue;
        }
        glm::vec3 unitTangent = d.dPdu * (1.0f / std::sqrt(tangentLength2));
        float r1 = 1.0f / std::sqrt(l1);
        float r2 = 1.0f / std::sqrt(l2);
        float r12 = 1.0f / std::sqrt(l12);
        float angle0 = approximateAcos(glm::dot(e1, e2) * r1 * r2);
        float angle1 = approximateAcos(-glm::dot(e1, e12) * r1 * r12);
        const float angle[3] = {angle0, angle1, glm::max(kPi - angle0 - angle1, 0.0f)};
        // w = sign(dot(cross(N, T), bitangent)) = -sign(det) * sign(dot(N, e1 x e2)) for bitangent = -dP/dv,
        // because cross(dP/du, dP/dv) = (e1 x e2) / det. Evaluated per corner, with that corner's normal.
        bool negativeDet = (d.uvDeterminant < 0.0f) != vGrowsUp;
        const Vertex* cornerVertex[3] = {&a, &b, &c};
        for (int k = 0; k < 3; ++k) {
            std::uint32_t v = corner[k];
            bool leftHanded = negativeDet == (glm::dot(cornerVertex[k]->normal, face) < 0.0f);
            if (leftHanded) {
                if (acc.leftHanded.empty()) acc.leftHanded.assign(vertexCount, glm::vec3(0.0f));
                acc.leftHanded[v] += angle[k] * unitTangent;
                acc.groups[v] |= kLeftHanded;
                acc.leftCorners[t] |= std::uint8_t(1u << k);
            } else {
                acc.rightHanded[v] += angle[k] * unitTangent;
                acc.groups[v] |= kRightHanded;
            }
        }
    }
    return acc;
}

// Gram-Schmidt of the summed tangent against n; false when nothing usable is left (no contribution, the
// sum cancelled out, or it lies along n).
bool orthonormalTangent(glm::vec3 sum, glm::vec3 unitNormal, glm::vec3& tangent) {
    glm::vec3 t = sum - unitNormal * glm::dot(unitNormal, sum);
    float length2 = glm::dot(t, t);
    if (!(length2 > 1e-10f * glm::dot(sum, sum)) || !(length2 > 1e-30f)) return false;
    tangent = t * (1.0f / std::sqrt(length2));
    return true;
}

glm::vec3 unitNormalOf(const Vertex& vertex) {
    float length2 = glm::dot(vertex.normal, vertex.normal);
    return length2 > 1e-30f ? vertex.normal * (1.0f / std::sqrt(length2)) : glm::vec3(0.0f, 0.0f, 1.0f);
}

// Writes vec4(T, w) for `sum`, or the fallback frame; returns whether the fallback was needed.
bool writeTangent(Vertex& vertex, glm::vec3 sum, float w) {
    glm::vec3 n = unitNormalOf(vertex);
    glm::vec3 t;
    bool usable = orthonormalTangent(sum, n, t);
    vertex.tangent = usable ? glm::vec4(t, w) : glm::vec4(anyPerpendicular(n), w);
    return !usable;
}

// Appends a copy of every vertex that received both handednesses, gives it the w = -1 frame, and points
// the w = -1 corners at it. Returns the number of copies.
std::size_t splitMixedVertices(Mesh& mesh, const Accumulation& acc, std::size_t& fallbacks) {
    const std::size_t originalCount = acc.groups.size();
    std::vector<std::uint32_t> copyOf(originalCount, 0);
    for (std::size_t v = 0; v < originalCount; ++v) {
        if (acc.groups[v] != (kRightHanded | kLeftHanded)) continue;
        copyOf[v] = std::uint32_t(mesh.vertices.size());
        Vertex copy = mesh.vertices[v];
        fallbacks += writeTangent(copy, acc.leftHanded[v], -1.0f) ? 1 : 0;
        mesh.vertices.push_back(copy);
    }
    const std::size_t splits = mesh.vertices.size() - originalCount;
    if (splits == 0) return 0;
    for (std::size_t t = 0; t < acc.leftCorners.size(); ++t) {
        if (acc.leftCorners[t] == 0) continue;
        for (std::size_t k = 0; k < 3; ++k) {
            std::uint32_t& index = mesh.indices[3 * t + k];
            if ((acc.leftCorners[t] >> k & 1u) != 0 && acc.groups[index] == (kRightHanded | kLeftHanded))
                index = copyOf[index];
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
    validateIndices(mesh);
    Accumulation acc;
    if (mesh.hasUvs) {
        acc = accumulateCorners(mesh, options.uvOrigin == UvOrigin::BottomLeft);
    } else { // no uvs: nothing defines a tangent, every vertex gets the fallback
        acc.rightHanded.assign(mesh.vertices.size(), glm::vec3(0.0f));
        acc.groups.assign(mesh.vertices.size(), 0);
    }
    stats.degenerateTriangles = mesh.hasUvs ? acc.degenerateTriangles : mesh.triangleCount();

    const std::size_t originalCount = mesh.vertices.size();
    if (!acc.leftHanded.empty()) stats.splitVertices = splitMixedVertices(mesh, acc, stats.fallbackVertices);
    for (std::size_t v = 0; v < originalCount; ++v) {
        std::uint8_t groups = acc.groups[v];
        bool onlyLeft = groups == kLeftHanded;
        glm::vec3 sum = onlyLeft ? acc.leftHanded[v] : acc.rightHanded[v];
        stats.fallbackVertices += writeTangent(mesh.vertices[v], sum, onlyLeft ? -1.0f : 1.0f) ? 1 : 0;
    }
    mesh.hasTangents = true;
    return stats;
}

} // namespace wrinkle
