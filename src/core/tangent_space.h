// Slides "Space Transform Matrix" and "UVW to Object Space Matrix": the lecture's TriM and UVW matrices and
// the per-triangle tangent T = dP/du and bitangent B = dP/dv they yield (DESIGN.md "Conventions").
//
// THE convention, stated once for the whole code base: the lecture multiplies ROW vectors from the left,
// p x M, with the translation in the last row. GLM multiplies COLUMN vectors from the right, so a GLM
// matrix is the lecture's matrix transposed: each GLM column is a lecture row.
//   glm::mat4 G(r0, r1, r2, r3)  =>  G * vec4(u, v, w, 1) == [u v w 1] x M  (M has rows r0..r3)
// and the lecture's product A x B is the GLM product G_B * G_A. lectureTimes() below spells this out.
#pragma once

#include <glm/glm.hpp>

namespace wrinkle {

// The lecture's row-vector product `row x M`, for M held as a GLM matrix whose columns are M's rows.
inline glm::vec4 lectureTimes(glm::vec4 row, const glm::mat4& m) {
    return m * row;
}

// The lecture's matrix product `a x b` (apply a, then b to a row vector) for GLM-held matrices.
inline glm::mat4 lectureProduct(const glm::mat4& a, const glm::mat4& b) {
    return b * a;
}

// TriM, rows P1-P0, P2-P0, N, P0: maps (0,0,0,1) -> P0, (1,0,0,1) -> P1, (0,1,0,1) -> P2, (0,0,1,0) -> N.
glm::mat4 triM(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 n);

// UVW ("to UVW"), rows (u1-u0, v1-v0, 0, 0), (u2-u0, v2-v0, 0, 0), (0,0,1,0), (u0, v0, 0, 1): the slides'
// garbled 8-column matrices, read for their intent. Maps (1,0,0,1) -> (u1, v1, 0, 1) and so on.
glm::mat4 uvw(glm::vec2 uv0, glm::vec2 uv1, glm::vec2 uv2);

// UVW^-1 x TriM, the "UVW to triangle in object space" matrix: rows T = dP/du, B = dP/dv, N, P(uv = 0),
// so [u v 0 1] x it = the point with texture coordinate (u, v). Full 4x4 inverse: the reference the closed
// form below is tested against, not what the tangent builder runs.
glm::mat4 uvwToObject(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 n, glm::vec2 uv0, glm::vec2 uv1,
                      glm::vec2 uv2);

// Rows T and B of UVW^-1 x TriM by the closed-form 2x2 solve (only that block of UVW needs inverting).
// B is dP/dv in the uv as given; the bitangent a normal map needs in glTF/Vulkan uv is -B (DESIGN.md).
struct TriangleDerivatives {
    glm::vec3 dPdu{0.0f};
    glm::vec3 dPdv{0.0f};
    float uvDeterminant = 0.0f; // du1*dv2 - du2*dv1: its sign is the triangle's uv orientation
};

// Inline: the tangent builder calls it once per triangle. Meaningless (Inf/NaN) when uvDeterminant is ~0;
// isDegenerateUv() tells that case.
// The numerators of the closed form, with e = position edges and d = uv edges from corner 0: dP/du * det
// and dP/dv * det. Enough for a direction (times sign(det)) without the division.
inline glm::vec3 dPduTimesDeterminant(glm::vec3 e1, glm::vec3 e2, glm::vec2 d1, glm::vec2 d2) {
    return d2.y * e1 - d1.y * e2;
}
inline glm::vec3 dPdvTimesDeterminant(glm::vec3 e1, glm::vec3 e2, glm::vec2 d1, glm::vec2 d2) {
    return d1.x * e2 - d2.x * e1;
}
inline float uvDeterminant(glm::vec2 d1, glm::vec2 d2) { return d1.x * d2.y - d2.x * d1.y; }

inline TriangleDerivatives triangleDerivatives(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec2 uv0,
                                               glm::vec2 uv1, glm::vec2 uv2) {
    glm::vec3 e1 = p1 - p0, e2 = p2 - p0;
    glm::vec2 d1 = uv1 - uv0, d2 = uv2 - uv0;
    float det = uvDeterminant(d1, d2);
    float inverse = 1.0f / det;
    return {dPduTimesDeterminant(e1, e2, d1, d2) * inverse, dPdvTimesDeterminant(e1, e2, d1, d2) * inverse, det};
}

// True when the uv triangle is (numerically) collinear: |det| is within float rounding of the products it
// is the difference of, so T and B would be noise or Inf. NaN uvs count as degenerate.
// The test on the two products of det = a - b, for callers that have them already.
inline bool isDeterminantNoise(float a, float b) { return !(glm::abs(a - b) > 1e-6f * (glm::abs(a) + glm::abs(b))); }

inline bool isDegenerateUv(glm::vec2 uv0, glm::vec2 uv1, glm::vec2 uv2) {
    glm::vec2 d1 = uv1 - uv0, d2 = uv2 - uv0;
    return isDeterminantNoise(d1.x * d2.y, d2.x * d1.y);
}

} // namespace wrinkle
