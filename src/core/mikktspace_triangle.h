// The per-triangle step of MikkTSpace (Mikkelsen 2008, "Simulation of Wrinkled Surfaces Revisited", §4;
// mmikk/MikkTSpace InitTriInfo): the lecture's T = dP/du and B = dP/dv from UVW^-1 x TriM
// (tangent_space.h), normalised and turned by the triangle's uv orientation, and the tests that decide
// whether the triangle may take part. Internal to core.
//
// Every decision MikkTSpace makes from these numbers (orientation, "group with anything", degenerate) is
// a comparison of floats, so the builder must reach the very same bits: each value below is computed with
// the reference's operations in the reference's order (and the build turns FMA contraction off). The
// triangle pass in SIMD lanes (mikktspace_lanes.cpp) repeats them lane by lane; a test checks both agree.
#pragma once

#include "core/tangent_space.h"

#include <cfloat>
#include <cmath>
#include <cstdint>

namespace wrinkle::mikk {

// Triangle flags, as the reference keeps them.
enum TriangleFlag : std::uint8_t {
    kDegenerate = 1,       // two corners at the same position: no part in groups, frames copied (epilogue)
    kGroupWithAny = 2,     // zero uv area or a zero derivative: joins the first group that reaches it
    kOrientPreserving = 4, // uv area > 0 in (u, v') with v' = 1 - v for glTF: the frame's w = +1
};

// The reference's "not zero": larger in magnitude than the smallest normal float.
inline bool notZero(float x) { return std::fabs(x) > FLT_MIN; }
inline bool anyNotZero(glm::vec3 v) { return notZero(v.x) || notZero(v.y) || notZero(v.z); }

// Dot product and squared length in the reference's order ((x + y) + z), independent of GLM's.
inline float dotInOrder(glm::vec3 a, glm::vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline glm::vec3 scaled(float s, glm::vec3 v) { return {s * v.x, s * v.y, s * v.z}; }
inline glm::vec3 normalisedInOrder(glm::vec3 v) { return scaled(1.0f / std::sqrt(dotInOrder(v, v)), v); }
// v minus its component along n: the reference's projection into the plane of a (unit) normal.
inline glm::vec3 projectedInOrder(glm::vec3 v, glm::vec3 n) { return v - scaled(dotInOrder(n, v), n); }
// Projected, then normalised unless nothing is left (the reference keeps a near-zero vector as it is).
inline glm::vec3 inPlaneUnit(glm::vec3 v, glm::vec3 n) {
    glm::vec3 p = projectedInOrder(v, n);
    return anyNotZero(p) ? normalisedInOrder(p) : p;
}

// The uv MikkTSpace is fed: (u, 1 - v) for glTF's top-left origin (as Blender's exporter does), (u, v)
// for a bottom-left one. Computed in float, as the exporter does: it decides which vertices weld.
inline glm::vec2 fedUv(glm::vec2 uv, bool vGrowsUp) { return {uv.x, vGrowsUp ? uv.y : 1.0f - uv.y}; }

struct TriangleDerivativesMikk {
    glm::vec3 tangent{0.0f};   // unit dP/du times the orientation sign; zero when unusable
    glm::vec3 bitangent{0.0f}; // unit dP/dv' likewise (it only decides splits at exactly opposite frames)
    std::uint8_t flags = 0;
};

inline bool samePosition(glm::vec3 a, glm::vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

// p: corner positions, t: fed uvs. The numerators of the lecture's closed form (tangent_space.h) are the
// reference's vOs and vOt; the orientation sign replaces the division by det.
inline TriangleDerivativesMikk triangleDerivativesMikk(const glm::vec3 (&p)[3], const glm::vec2 (&t)[3]) {
    TriangleDerivativesMikk out;
    if (samePosition(p[0], p[1]) || samePosition(p[0], p[2]) || samePosition(p[1], p[2])) {
        out.flags = kDegenerate;
        return out;
    }
    const glm::vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
    const glm::vec2 d1 = t[1] - t[0], d2 = t[2] - t[0];
    const float area = uvDeterminant(d1, d2); // twice the signed uv area
    const glm::vec3 dPdu = dPduTimesDeterminant(e1, e2, d1, d2), dPdv = dPdvTimesDeterminant(e1, e2, d1, d2);
    out.flags = kGroupWithAny | (area > 0.0f ? kOrientPreserving : 0);
    if (!notZero(area)) return out;
    const float sign = area > 0.0f ? 1.0f : -1.0f, absArea = std::fabs(area);
    const float lengthU = std::sqrt(dotInOrder(dPdu, dPdu)), lengthV = std::sqrt(dotInOrder(dPdv, dPdv));
    if (notZero(lengthU)) out.tangent = scaled(sign / lengthU, dPdu);
    if (notZero(lengthV)) out.bitangent = scaled(sign / lengthV, dPdv);
    if (notZero(lengthU / absArea) && notZero(lengthV / absArea)) out.flags &= std::uint8_t(~kGroupWithAny);
    return out;
}

} // namespace wrinkle::mikk
