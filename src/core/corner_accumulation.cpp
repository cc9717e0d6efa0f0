// The triangle pass of the tangent builder (DESIGN.md "Per-vertex frame"; angle weights as MikkTSpace).
// Triangles go through in blocks held as a struct of arrays, one short loop per stage: gather (scalar),
// measure and weigh (plain float arithmetic the compiler turns into SIMD), scatter (scalar). One loop doing
// a whole triangle was a single chain of divisions, square roots and polynomials: 2.5x slower. In the SIMD
// stages choices are arithmetic (copysign, 0/1 products) and tests are 0/1 values, never `?:` on floats,
// which GCC will not vectorise under the default -ftrapping-math.
#include "core/corner_accumulation.h"

#include <bit>
#include <cmath>
#include <cstddef>
#include <string>

#include "core/error.h"
#include "core/tangent_space.h"

namespace wrinkle {
namespace {

constexpr std::size_t kBlock = 64;
constexpr float kPi = 3.14159265358979f;

// What the pass reads of a vertex: its first 32 bytes, in the same layout, so that the copy is two
// 16-byte moves instead of eight scalar ones.
struct CornerData {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 uv;
};
static_assert(sizeof(CornerData) == 32 && offsetof(Vertex, normal) == offsetof(CornerData, normal) &&
                  offsetof(Vertex, uv) == offsetof(CornerData, uv),
              "CornerData must mirror the head of Vertex");

struct TriangleBlock {
    CornerData corner[3][kBlock];
    float tx[kBlock], ty[kBlock], tz[kBlock];          // dP/du * |det|: the direction of dP/du
    float faceLength2[kBlock];                         // |e1 x e2|^2
    float tangentLength2[kBlock];
    float edgeDot[2][kBlock];  // the dot products of the two edges at corners 0 and 1
    float weight[3][kBlock];   // corner angle / |t|
    std::int32_t valid[kBlock];
    std::int32_t leftCorners[kBlock]; // bit k: corner k has w = -1
};

void gather(const Mesh& mesh, std::size_t first, std::size_t count, TriangleBlock& b) {
    const Vertex* vertices = mesh.vertices.data();
    const std::uint32_t* indices = mesh.indices.data() + 3 * first;
    const std::size_t vertexCount = mesh.vertices.size();
    for (std::size_t j = 0; j < count; ++j) {
        for (int k = 0; k < 3; ++k) {
            std::uint32_t index = indices[3 * j + std::size_t(k)];
            if (index >= vertexCount)
                throw Error("mesh index " + std::to_string(index) + " is out of range (" +
                            std::to_string(vertexCount) + " vertices)");
            const Vertex& vertex = vertices[index];
            b.corner[k][j] = CornerData{vertex.position, vertex.normal, vertex.uv};
        }
    }
}

// Edges, uv determinant, validity and each corner's handedness. Degenerate triangles compute garbage
// (maybe NaN) here and in weigh(); scatter() skips them.
void measure(std::size_t count, bool vGrowsUp, TriangleBlock& b) {
    for (std::size_t j = 0; j < count; ++j) {
        const CornerData &c0 = b.corner[0][j], &c1 = b.corner[1][j], &c2 = b.corner[2][j];
        glm::vec3 e1 = c1.position - c0.position, e2 = c2.position - c0.position;
        glm::vec2 d1 = c1.uv - c0.uv, d2 = c2.uv - c0.uv;
        glm::vec3 face = glm::cross(e1, e2);
        float detA = d1.x * d2.y, detB = d2.x * d1.y, det = detA - detB;
        glm::vec3 t = dPduTimesDeterminant(e1, e2, d1, d2) * std::copysign(1.0f, det);
        float faceLength2 = glm::dot(face, face), tangentLength2 = glm::dot(t, t);
        // Zero area (sin of the angle at corner 0 below 1e-6, or NaN), collinear uvs, or an overflow.
        b.valid[j] = std::int32_t(faceLength2 > 1e-12f * glm::dot(e1, e1) * glm::dot(e2, e2)) &
                     std::int32_t(!isDeterminantNoise(detA, detB)) & std::int32_t(tangentLength2 > 0.0f) &
                     std::int32_t(tangentLength2 < INFINITY);
        b.tx[j] = t.x, b.ty[j] = t.y, b.tz[j] = t.z;
        b.faceLength2[j] = faceLength2;
        b.tangentLength2[j] = tangentLength2;
        b.edgeDot[0][j] = glm::dot(e1, e2);
        b.edgeDot[1][j] = glm::dot(e1, c1.position - c2.position);
        // w = -sign(det) * sign(dot(N, e1 x e2)) for bitangent = -dP/dv, since cross(dP/du, dP/dv) is
        // (e1 x e2) / det; per corner, with that corner's own normal.
        std::int32_t negativeDet = std::int32_t(det < 0.0f) ^ std::int32_t(vGrowsUp);
        std::int32_t left = 0;
        for (int k = 0; k < 3; ++k) {
            std::int32_t against = std::int32_t(glm::dot(b.corner[k][j].normal, face) < 0.0f);
            left |= (1 ^ negativeDet ^ against) << k;
        }
        b.leftCorners[j] = left;
    }
}

// atan2(y, x) for y > 0 within 1e-5 rad (Abramowitz & Stegun 4.4.49 on [0, 1], unfolded by symmetry).
inline float approximateAtan2(float y, float x) {
    float ax = std::abs(x);
    float spread = std::abs(ax - y);
    float r = (ax + y - spread) / (ax + y + spread); // min / max
    float r2 = r * r;
    float a = r * (0.9998660f + r2 * (-0.3302995f + r2 * (0.1801410f + r2 * (-0.0851330f + r2 * 0.0208351f))));
    a = 0.25f * kPi + std::copysign(1.0f, y - ax) * (0.25f * kPi - a); // y > |x|: pi/2 - a
    return 0.5f * kPi + std::copysign(1.0f, x) * (a - 0.5f * kPi);     // x < 0: pi - a
}

// 1 / sqrt(x) within 5e-6 relative for normal positive floats: the bit-pattern estimate and two Newton
// steps (Lomont 2003, "Fast inverse square root"). std::sqrt would do, but its errno path keeps the loop
// from SIMD and it was a tenth of the pass. x below FLT_MIN (a triangle of 1e-19 area) gets a rougher,
// still finite and positive, weight.
inline float approximateInverseSqrt(float x) {
    float y = std::bit_cast<float>(0x5f375a86u - (std::bit_cast<std::uint32_t>(x) >> 1));
    y *= 1.5f - 0.5f * x * y * y;
    return y * (1.5f - 0.5f * x * y * y);
}

// Corner angles atan2(|e1 x e2|, edge dot): one cross product serves all three corners, no edge needs
// normalising, and std::acos would cost more than the rest of the pass. Over |t|, so that each triangle
// adds its unit tangent times the angle.
void weigh(std::size_t count, TriangleBlock& b) {
    for (std::size_t j = 0; j < count; ++j) {
        float faceLength = b.faceLength2[j] * approximateInverseSqrt(b.faceLength2[j]);
        float perLength = approximateInverseSqrt(b.tangentLength2[j]);
        float angle0 = approximateAtan2(faceLength, b.edgeDot[0][j]);
        float angle1 = approximateAtan2(faceLength, b.edgeDot[1][j]);
        float angle2 = kPi - angle0 - angle1;
        b.weight[0][j] = angle0 * perLength;
        b.weight[1][j] = angle1 * perLength;
        b.weight[2][j] = 0.5f * (angle2 + std::abs(angle2)) * perLength; // max(angle2, 0)
    }
}

void scatter(const Mesh& mesh, std::size_t first, std::size_t count, const TriangleBlock& b, CornerSums& sums) {
    const std::uint32_t* indices = mesh.indices.data() + 3 * first;
    for (std::size_t j = 0; j < count; ++j) {
        if (b.valid[j] == 0) {
            ++sums.degenerateTriangles;
            continue;
        }
        sums.leftCorners[first + j] = std::uint8_t(b.leftCorners[j]);
        glm::vec4 t{b.tx[j], b.ty[j], b.tz[j], 0.0f};
        for (int k = 0; k < 3; ++k) {
            std::uint32_t vertex = indices[3 * j + std::size_t(k)];
            glm::vec4 contribution = b.weight[k][j] * t + glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
            if ((b.leftCorners[j] >> k & 1) != 0) {
                if (sums.leftHanded.empty()) sums.leftHanded.assign(sums.rightHanded.size(), CornerSum(0.0f));
                sums.leftHanded[vertex] += contribution;
            } else {
                sums.rightHanded[vertex] += contribution;
            }
        }
    }
}

} // namespace

CornerSums accumulateCorners(const Mesh& mesh, bool vGrowsUp) {
    CornerSums sums;
    sums.rightHanded.assign(mesh.vertices.size(), CornerSum(0.0f));
    sums.leftCorners.assign(mesh.triangleCount(), 0);
    TriangleBlock block;
    for (std::size_t first = 0; first < mesh.triangleCount(); first += kBlock) {
        std::size_t count = glm::min(kBlock, mesh.triangleCount() - first);
        gather(mesh, first, count, block);
        measure(count, vGrowsUp, block);
        weigh(count, block);
        scatter(mesh, first, count, block, sums);
    }
    return sums;
}

} // namespace wrinkle
