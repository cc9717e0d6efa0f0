// The SIMD passes of the MikkTSpace builder (mikktspace_lanes.h; Mikkelsen 2008 §4, the reference's
// InitTriInfo and EvalTspace). The triangle pass gathers W triangles into lanes (triangle_lanes.h) and
// computes the reference's flags with its operations in its order (exact square roots and divisions: the
// flags are float comparisons), then per corner the angle-weighted projected tangent and bitangent, where
// approximations do (their error, 1e-5, is far below the 0.01 deg the frames must meet). Width 8 with AVX2
// where the CPU has it, 4 elsewhere; both do the same operations per lane and scatter in triangle order,
// so both give the same bits (tested).
#include "core/mikktspace_lanes.h"

#include "core/cpu_features.h"
#include "core/mikktspace_triangle.h"
#include "core/tangent_frames.h"
#include "core/triangle_lanes.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>

namespace wrinkle::mikk {
namespace {

using namespace lanes;

// A corner whose projected vectors are shorter than this (squared, relative) is left to the exact path.
constexpr float kNearNormal = 1e-4f; // within 0.57 deg of N
// ... and so is one whose normal's squared length is further than this from 1: the fast angle assumes it.
constexpr float kUnitNormal = 1e-4f;

template <int W>
struct Contributions {
    Float4 add[3][2][W]; // [corner][sum][lane]: the VertexBlock sums to add
    std::uint8_t flags[W];
};

template <typename F>
WRINKLE_LANE_INLINE F squareRoot(F x) {
    for (int l = 0; l < int(sizeof(F) / 4); ++l)
        x[l] = std::sqrt(x[l]);
    return x;
}

template <typename F, typename I>
WRINKLE_LANE_INLINE I samePosition(const F (&a)[3], const F (&b)[3]) {
    return (a[0] == b[0]) & (a[1] == b[1]) & (a[2] == b[2]);
}

// mikktspace_triangle.h's triangleDerivativesMikk lane by lane: the flags exactly, the unit derivatives
// (turned by the orientation) approximately.
template <int W>
WRINKLE_LANE_INLINE void measureTriangles(const Group<W>& g, bool vGrowsUp, typename Lanes<W>::F (&u)[3],
                                          typename Lanes<W>::F (&v)[3], typename Lanes<W>::F& sign,
                                          std::uint8_t (&flags)[W]) {
    using F = typename Lanes<W>::F;
    using I = typename Lanes<W>::I;
    const F(&p)[3][3] = g.position;
    F fedV[3];
    for (int k = 0; k < 3; ++k)
        fedV[k] = vGrowsUp ? g.uv[k][1] : 1.0f - g.uv[k][1];
    const F d1u = g.uv[1][0] - g.uv[0][0], d1v = fedV[1] - fedV[0];
    const F d2u = g.uv[2][0] - g.uv[0][0], d2v = fedV[2] - fedV[0];
    const F area = d1u * d2v - d2u * d1v;
    F dPdu[3], dPdv[3];
    for (int a = 0; a < 3; ++a) {
        const F e1 = p[1][a] - p[0][a], e2 = p[2][a] - p[0][a];
        dPdu[a] = d2v * e1 - d1v * e2;
        dPdv[a] = d1u * e2 - d2u * e1;
    }
    const I degenerate = samePosition<F, I>(p[0], p[1]) | samePosition<F, I>(p[0], p[2]) | samePosition<F, I>(p[1], p[2]);
    const I preserving = area > 0.0f;
    const F absArea = absolute(area), lengthU2 = dot3(dPdu, dPdu), lengthV2 = dot3(dPdv, dPdv);
    const I good = (absArea > FLT_MIN) & (squareRoot(lengthU2) / absArea > FLT_MIN) &
                   (squareRoot(lengthV2) / absArea > FLT_MIN);
    for (int l = 0; l < W; ++l)
        flags[l] = degenerate[l] ? std::uint8_t(kDegenerate)
                                 : std::uint8_t((good[l] ? 0 : int(kGroupWithAny)) | (preserving[l] ? int(kOrientPreserving) : 0));
    sign = select(preserving, F{} + 1.0f, F{} - 1.0f);
    const F perU = sign * approximateInverseSqrt(lengthU2), perV = sign * approximateInverseSqrt(lengthV2);
    for (int a = 0; a < 3; ++a)
        u[a] = dPdu[a] * perU, v[a] = dPdv[a] * perV;
}

// Per corner, with n its normal: the angle between its edges projected into n's plane (atan2 of
// |n . (e1 x e2)| and the projected edges' dot product: no normalisation needed), u projected and
// normalised, and the sine of the angle from projected u to projected v, n . (u x v) / (|u_p| |v_p|)
// (projection keeps the normal component of a cross product). A corner whose
// u, v or an edge lies within 0.6 deg of N, or whose normal is not unit length, gets NaN for the sine
// (mikktspace_pool.h): there only the reference's own arithmetic decides.
template <int W>
WRINKLE_LANE_INLINE void measure(const Group<W>& g, bool vGrowsUp, Contributions<W>& out) {
    using F = typename Lanes<W>::F;
    using I = typename Lanes<W>::I;
    F u[3], v[3], sign;
    measureTriangles(g, vGrowsUp, u, v, sign, out.flags);
    const F(&p)[3][3] = g.position;
    F face[3], uv[3];
    {
        F e1[3], e2[3];
        for (int a = 0; a < 3; ++a)
            e1[a] = p[1][a] - p[0][a], e2[a] = p[2][a] - p[0][a];
        face[0] = e1[1] * e2[2] - e1[2] * e2[1], face[1] = e1[2] * e2[0] - e1[0] * e2[2];
        face[2] = e1[0] * e2[1] - e1[1] * e2[0];
        uv[0] = u[1] * v[2] - u[2] * v[1], uv[1] = u[2] * v[0] - u[0] * v[2], uv[2] = u[0] * v[1] - u[1] * v[0];
    }
    for (int k = 0; k < 3; ++k) {
        const F(&n)[3] = g.normal[k];
        F toPrev[3], toNext[3];
        for (int a = 0; a < 3; ++a)
            toPrev[a] = p[(k + 2) % 3][a] - p[k][a], toNext[a] = p[(k + 1) % 3][a] - p[k][a];
        const F alongPrev = dot3(n, toPrev), alongNext = dot3(n, toNext);
        const F prev2 = dot3(toPrev, toPrev), next2 = dot3(toNext, toNext);
        const F angle = approximateAtan2(absolute(dot3(n, face)), dot3(toPrev, toNext) - alongPrev * alongNext);
        const F nu = dot3(n, u), nv = dot3(n, v);
        const F pu2 = 1.0f - nu * nu, pv2 = 1.0f - nv * nv; // u, v and n unit
        const I unsure = (pu2 < kNearNormal) | (pv2 < kNearNormal) | (prev2 - alongPrev * alongPrev < kNearNormal * prev2) |
                         (next2 - alongNext * alongNext < kNearNormal * next2) |
                         (absolute(dot3(n, n) - 1.0f) > kUnitNormal);
        const F perU = approximateInverseSqrt(pu2);
        F pu[3];
        for (int a = 0; a < 3; ++a)
            pu[a] = (u[a] - nu * n[a]) * perU;
        const F sine = dot3(n, uv) * perU * approximateInverseSqrt(pv2);
        const F weighted[4] = {angle * pu[0], angle * pu[1], angle * pu[2], angle * sign};
        const F unit[4] = {pu[0], pu[1], pu[2], select(unsure, F{} + NAN, sine)};
        transposeToFours<W>(weighted, out.add[k][0]);
        transposeToFours<W>(unit, out.add[k][1]);
    }
}

// Hands each corner's contribution to the pool, triangle by triangle, corners in order: the same
// additions in the same order whatever the lane count.
template <int W>
WRINKLE_LANE_INLINE void scatter(const Group<W>& g, const Contributions<W>& c, int lanes, std::size_t first,
                                 VertexPool& pool, std::uint8_t* flags) {
    for (int l = 0; l < lanes; ++l) {
        const std::uint8_t f = c.flags[l];
        flags[first + std::size_t(l)] = f;
        const std::uint8_t seen = (f & (kDegenerate | kGroupWithAny)) != 0 ? kSeenUnusable
                                  : (f & kOrientPreserving) != 0           ? kSeenPreserving
                                                                           : kSeenReversing;
        const auto corner = std::uint32_t(3 * (first + std::size_t(l)));
        for (int k = 0; k < 3; ++k)
            pool.add(g.index(k, l), corner + std::uint32_t(k), g.index((k + 1) % 3, l), g.index((k + 2) % 3, l), seen,
                     c.add[k][0][l], c.add[k][1][l]);
    }
}

template <int W>
WRINKLE_LANE_INLINE void sumGroups(const Mesh& mesh, bool vGrowsUp, VertexPool& pool, std::uint8_t* flags) {
    Contributions<W> contributions;
    forEachTriangleGroup<W>(mesh, [&](const Group<W>& group, int lanes, std::size_t first) WRINKLE_LANE_LAMBDA {
        measure(group, vGrowsUp, contributions);
        scatter(group, contributions, lanes, first, pool, flags);
        pool.flush();
    });
}

void sumFourLanes(const Mesh& mesh, bool vGrowsUp, VertexPool& pool, std::uint8_t* flags) {
    sumGroups<4>(mesh, vGrowsUp, pool, flags);
}
#if WRINKLE_X86_DISPATCH
[[gnu::target("avx2")]] void sumEightLanes(const Mesh& mesh, bool vGrowsUp, VertexPool& pool, std::uint8_t* flags) {
    sumGroups<8>(mesh, vGrowsUp, pool, flags);
}
#endif

} // namespace

std::vector<std::uint8_t> sumCorners(const Mesh& mesh, bool vGrowsUp, VertexPool& pool, CornerLanes lanes) {
    std::vector<std::uint8_t> flags(mesh.triangleCount());
    if (mesh.triangleCount() == 0) return flags;
#if WRINKLE_X86_DISPATCH
    if (lanes == CornerLanes::Eight && cpuHasAvx2()) {
        sumEightLanes(mesh, vGrowsUp, pool, flags.data());
        return flags;
    }
#endif
    (void)lanes;
    sumFourLanes(mesh, vGrowsUp, pool, flags.data());
    return flags;
}

glm::vec4 perpendicularFrame(glm::vec3 normal) {
    const float length = glm::length(normal);
    return glm::vec4(anyPerpendicular(length > 0.0f ? normal / length : glm::vec3(0, 0, 1)), 1.0f);
}

} // namespace wrinkle::mikk
