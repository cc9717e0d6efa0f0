// The triangle pass of the tangent builder (DESIGN.md "Per-vertex frame"; angle weights as MikkTSpace).
// Triangles go through W at a time, one triangle per SIMD lane: gather the corners' vertices, measure
// and weigh in lanes, then scatter each corner's contribution into its vertex's sum in triangle order.
// The arithmetic is written once on GCC/Clang vector types (simd_lanes.h); it runs 8 lanes wide with
// AVX2 where the CPU has it, 4 wide elsewhere. Every width performs the same IEEE
// operations per lane in the same order (the build turns FMA contraction off), and the scatter adds in
// triangle order, so all give the same bits (tested). Choices are bit masks, never `?:` on floats, and
// there are no libm calls: atan2 and 1/sqrt are polynomial and Newton approximations.
#include "core/corner_accumulation.h"

#include "core/cpu_features.h"
#include "core/error.h"
#include "core/simd_lanes.h"
#include "core/triangle_lanes.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>

namespace wrinkle {
namespace {

using namespace lanes;

// What a group gives the scatter: per corner and lane the CornerSum to add, (weighted T, 1), or zero for
// a degenerate triangle.
template <int W>
struct Contributions {
    Float4 add[3][W];                    // [corner][lane]
    alignas(4 * W) std::int32_t left[W]; // bit k: corner k has w = -1 (0 when not valid)
    unsigned validLanes;                 // bit l: lane l's triangle is not degenerate
    bool anyLeft;                        // some lane has a w = -1 corner
};

// Edges, uv determinant, validity, corner angles over |t| and each corner's handedness, for W lanes.
// w = -sign(det) * sign(dot(N, e1 x e2)) for bitangent = -dP/dv, since cross(dP/du, dP/dv) is
// (e1 x e2) / det; per corner, with that corner's own normal. Degenerate lanes compute garbage (maybe
// NaN) that the valid mask zeroes.
template <int W>
WRINKLE_LANE_INLINE void measure(const Group<W>& g, bool vGrowsUp, Contributions<W>& out) {
    using F = typename Lanes<W>::F;
    using I = typename Lanes<W>::I;
    const F(&p)[3][3] = g.position;
    F e1[3], e2[3], c21[3];
    for (int a = 0; a < 3; ++a)
        e1[a] = p[1][a] - p[0][a], e2[a] = p[2][a] - p[0][a], c21[a] = p[1][a] - p[2][a];
    F d1u = g.uv[1][0] - g.uv[0][0], d1v = g.uv[1][1] - g.uv[0][1];
    F d2u = g.uv[2][0] - g.uv[0][0], d2v = g.uv[2][1] - g.uv[0][1];
    F face[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    F detA = d1u * d2v, detB = d2u * d1v, det = detA - detB;
    F s = signOf(det);
    F t[3]; // dP/du * |det|: the direction of dP/du
    for (int a = 0; a < 3; ++a)
        t[a] = (d2v * e1[a] - d1v * e2[a]) * s;
    F faceLength2 = dot3(face, face), tangentLength2 = dot3(t, t);
    // Zero area (sin of the angle at corner 0 below 1e-6, or NaN), collinear uvs, or an overflow.
    I valid = (faceLength2 > 1e-12f * dot3(e1, e1) * dot3(e2, e2)) &
              (absolute(detA - detB) > 1e-6f * (absolute(detA) + absolute(detB))) & (tangentLength2 > 0.0f) &
              (tangentLength2 < INFINITY);
    // Corner angles atan2(|e1 x e2|, edge dot): one cross product serves all three corners, no edge
    // needs normalising. Over |t|, so that each triangle adds its unit tangent times the angle.
    F faceLength = faceLength2 * approximateInverseSqrt(faceLength2);
    F perLength = approximateInverseSqrt(tangentLength2);
    F angle0 = approximateAtan2(faceLength, dot3(e1, e2));
    F angle1 = approximateAtan2(faceLength, dot3(e1, c21));
    F angle2 = kLanePi - angle0 - angle1;
    F weight[3] = {angle0 * perLength, angle1 * perLength, 0.5f * (angle2 + absolute(angle2)) * perLength};
    I negativeDet = (det < 0.0f) ^ (vGrowsUp ? I{} - 1 : I{});
    I left = I{};
    for (int k = 0; k < 3; ++k) {
        I against = dot3(g.normal[k], face) < 0.0f;
        left |= ~(negativeDet ^ against) & (1 << k); // w = -1 unless exactly one of the two flips it
        const F rows[4] = {bitsAnd(weight[k] * t[0], valid), bitsAnd(weight[k] * t[1], valid),
                           bitsAnd(weight[k] * t[2], valid), bitsAnd(F{} + 1.0f, valid)};
        transposeToFours<W>(rows, out.add[k]);
    }
    I leftBits = left & valid;
    std::memcpy(out.left, &leftBits, sizeof leftBits);
    I anyLeft = leftBits;
    out.validLanes = 0;
    for (int l = 0; l < W; ++l)
        anyLeft[0] |= anyLeft[l], out.validLanes |= unsigned(valid[l] & 1) << l;
    out.anyLeft = anyLeft[0] != 0;
}

// Where the scatter writes, as plain pointers: reached through the vectors, every store (a memcpy, which
// may alias anything) made the compiler reload them.
struct ScatterTargets {
    CornerSums& sums;
    CornerSum* right;
    CornerSum* left = nullptr; // allocated on the first w = -1 corner
    std::uint8_t* leftCorners;
    std::size_t degenerate = 0;

    explicit ScatterTargets(CornerSums& s)
        : sums(s), right(s.rightHanded.data()), leftCorners(s.leftCorners.data()) {}
    void allocateLeft() {
        sums.leftHanded = ZeroedArray<CornerSum>(sums.rightHanded.size());
        left = sums.leftHanded.data();
    }
    ~ScatterTargets() { sums.degenerateTriangles += degenerate; }
};

// Adds each corner's contribution to its vertex's sum, triangle by triangle, corners in order: the
// order of the additions is the same whatever the lane count.
template <int W>
WRINKLE_LANE_INLINE void scatter(const Group<W>& g, const Contributions<W>& c, int lanes, std::size_t first,
                                 ScatterTargets& to) {
    auto add = [&](CornerSum* sums, int k, int l) {
        CornerSum* sum = sums + g.index(k, l);
        Float4 now;
        std::memcpy(&now, sum, sizeof now);
        now += c.add[k][l];
        std::memcpy(sum, &now, sizeof now);
    };
    to.degenerate += std::size_t(std::popcount(~c.validLanes & ((1u << lanes) - 1u)));
    if (!c.anyLeft) { // the common case: every corner goes to the w = +1 sums (degenerate ones add zero)
        for (int l = 0; l < lanes; ++l)
            for (int k = 0; k < 3; ++k)
                add(to.right, k, l);
        return;
    }
    if (to.left == nullptr) to.allocateLeft();
    for (int l = 0; l < lanes; ++l) {
        const auto left = std::uint32_t(c.left[l]);
        to.leftCorners[first + std::size_t(l)] = std::uint8_t(left);
        for (int k = 0; k < 3; ++k)
            add((left >> k & 1u) != 0 ? to.left : to.right, k, l);
    }
}

template <int W>
WRINKLE_LANE_INLINE void accumulateGroups(const Mesh& mesh, bool vGrowsUp, CornerSums& sums) {
    ScatterTargets targets(sums);
    Contributions<W> contributions;
    forEachTriangleGroup<W>(mesh, [&](const Group<W>& group, int lanes, std::size_t first) WRINKLE_LANE_LAMBDA {
        measure(group, vGrowsUp, contributions);
        scatter(group, contributions, lanes, first, targets);
    });
}

void accumulateFourLanes(const Mesh& mesh, bool vGrowsUp, CornerSums& sums) {
    accumulateGroups<4>(mesh, vGrowsUp, sums);
}

#if WRINKLE_X86_DISPATCH
// The same code, 8 lanes wide in AVX2 registers. (16 lanes in AVX-512 ones measured twice as slow as
// 8 here, 96-124 ms against 50 for the 1M-vertex sphere's triangle pass, and was dropped.)
[[gnu::target("avx2")]] void accumulateEightLanes(const Mesh& mesh, bool vGrowsUp, CornerSums& sums) {
    accumulateGroups<8>(mesh, vGrowsUp, sums);
}
#endif

} // namespace

CornerSums accumulateCorners(const Mesh& mesh, bool vGrowsUp, CornerLanes lanes) {
    CornerSums sums;
    sums.rightHanded = ZeroedArray<CornerSum>(mesh.vertices.size());
    sums.leftCorners = ZeroedArray<std::uint8_t>(mesh.triangleCount());
    if (mesh.triangleCount() == 0) return sums;
#if WRINKLE_X86_DISPATCH
    if (lanes == CornerLanes::Eight && cpuHasAvx2()) {
        accumulateEightLanes(mesh, vGrowsUp, sums);
        return sums;
    }
#endif
    (void)lanes;
    accumulateFourLanes(mesh, vGrowsUp, sums);
    return sums;
}

} // namespace wrinkle
