// Slides "Space Transform Matrix" and "UVW to Object Space Matrix": TriM, UVW and UVW^-1 x TriM.
#include "core/tangent_space.h"
#include "core_test_util.h"

#include <cmath>
#include <gtest/gtest.h>

namespace wrinkle {
namespace {

using test::near;

const glm::vec3 kP0{0.3f, -1.2f, 2.0f}, kP1{1.7f, -0.4f, 2.5f}, kP2{0.1f, 0.9f, 1.1f};
const glm::vec3 kN = glm::normalize(glm::cross(kP1 - kP0, kP2 - kP0));
const glm::vec2 kUv0{0.2f, 0.7f}, kUv1{0.9f, 0.5f}, kUv2{0.35f, 0.05f};

TEST(TriM, MapsTheUnitTriangleToTheTriangleAsOnTheSlide) {
    glm::mat4 m = triM(kP0, kP1, kP2, kN);
    EXPECT_TRUE(near(lectureTimes({0, 0, 0, 1}, m), glm::vec4(kP0, 1.0f), 1e-6f)); // P0 x TriM = V0
    EXPECT_TRUE(near(lectureTimes({1, 0, 0, 1}, m), glm::vec4(kP1, 1.0f), 1e-6f)); // P1 x TriM = V1
    EXPECT_TRUE(near(lectureTimes({0, 1, 0, 1}, m), glm::vec4(kP2, 1.0f), 1e-6f)); // P2 x TriM = V2
    EXPECT_TRUE(near(lectureTimes({0, 0, 1, 0}, m), glm::vec4(kN, 0.0f), 1e-6f));  // the direction -> N
}

TEST(TriM, ReadingTheSlideRowMajorIntoGlmIsDetected) {
    // The slide's `p x TriM` typed literally, as GLM's row-vector product (which reads the matrix's columns
    // as its rows), no longer maps P1 -> V1: what lectureTimes() exists to prevent.
    glm::mat4 m = triM(kP0, kP1, kP2, kN);
    EXPECT_FALSE(near(glm::vec4(1, 0, 0, 1) * m, glm::vec4(kP1, 1.0f), 1e-3f));
    EXPECT_FALSE(near(glm::vec4(0, 0, 1, 0) * m, glm::vec4(kN, 0.0f), 1e-3f));
}

TEST(Uvw, MapsTheUnitTriangleToTheUvTriangle) {
    glm::mat4 m = uvw(kUv0, kUv1, kUv2);
    EXPECT_TRUE(near(lectureTimes({0, 0, 0, 1}, m), glm::vec4(kUv0, 0, 1), 1e-6f));
    EXPECT_TRUE(near(lectureTimes({1, 0, 0, 1}, m), glm::vec4(kUv1, 0, 1), 1e-6f));
    EXPECT_TRUE(near(lectureTimes({0, 1, 0, 1}, m), glm::vec4(kUv2, 0, 1), 1e-6f));
    EXPECT_TRUE(near(lectureTimes({0, 0, 1, 0}, m), glm::vec4(0, 0, 1, 0), 1e-6f));
}

TEST(UvwToObject, MapsEveryCornersUvToItsPosition) {
    glm::mat4 m = uvwToObject(kP0, kP1, kP2, kN, kUv0, kUv1, kUv2);
    EXPECT_TRUE(near(lectureTimes({kUv0, 0, 1}, m), glm::vec4(kP0, 1), 1e-5f));
    EXPECT_TRUE(near(lectureTimes({kUv1, 0, 1}, m), glm::vec4(kP1, 1), 1e-5f));
    EXPECT_TRUE(near(lectureTimes({kUv2, 0, 1}, m), glm::vec4(kP2, 1), 1e-5f));
}

TEST(UvwToObject, GlmProductInTheLecturesOrderIsDetected) {
    // Writing UVW^-1 x TriM as the GLM product inverse(UVW) * TriM applies the matrices the wrong way round.
    glm::mat4 wrong = glm::inverse(uvw(kUv0, kUv1, kUv2)) * triM(kP0, kP1, kP2, kN);
    EXPECT_FALSE(near(wrong * glm::vec4(kUv1, 0, 1), glm::vec4(kP1, 1), 1e-2f));
}

TEST(UvwToObject, RowsAreTheClosedFormTBNAndP) {
    glm::mat4 m = uvwToObject(kP0, kP1, kP2, kN, kUv0, kUv1, kUv2);
    TriangleDerivatives d = triangleDerivatives(kP0, kP1, kP2, kUv0, kUv1, kUv2);
    EXPECT_TRUE(near(m[0], glm::vec4(d.dPdu, 0), 1e-5f));
    EXPECT_TRUE(near(m[1], glm::vec4(d.dPdv, 0), 1e-5f));
    EXPECT_TRUE(near(m[2], glm::vec4(kN, 0), 1e-6f));
    EXPECT_TRUE(near(m[3], glm::vec4(kP0 - kUv0.x * d.dPdu - kUv0.y * d.dPdv, 1), 1e-5f)); // P(uv = 0)
    // Must-fail twins, the closed form fed the wrong uvs: the OpenGL origin (v' = 1 - v) negates dP/dv;
    // u and v swapped (a flipped channel) gives dP/dv for dP/du.
    auto openGl = [](glm::vec2 uv) { return glm::vec2(uv.x, 1.0f - uv.y); };
    auto swapped = [](glm::vec2 uv) { return glm::vec2(uv.y, uv.x); };
    TriangleDerivatives flippedV =
        triangleDerivatives(kP0, kP1, kP2, openGl(kUv0), openGl(kUv1), openGl(kUv2));
    TriangleDerivatives flippedChannels =
        triangleDerivatives(kP0, kP1, kP2, swapped(kUv0), swapped(kUv1), swapped(kUv2));
    EXPECT_TRUE(near(flippedV.dPdu, d.dPdu, 1e-5f)); // T does not care where v starts...
    EXPECT_FALSE(near(m[1], glm::vec4(flippedV.dPdv, 0), 1e-2f)); // ...B does
    EXPECT_FALSE(near(m[0], glm::vec4(flippedChannels.dPdu, 0), 1e-2f));
}

// A plane through `origin` with orthonormal in-plane axes (ex, ey) and uv = A (x, y) + offset: then
// P(uv) = origin + [ex ey] A^-1 (uv - offset), so dP/du and dP/dv are the columns of [ex ey] A^-1.
struct AffineUvCase {
    const char* name;
    glm::mat2 a;
};

class PlaneWithAffineUvs : public ::testing::TestWithParam<AffineUvCase> {};

TEST_P(PlaneWithAffineUvs, TriangleDerivativesAreExactlyTheUvPartials) {
    const glm::vec3 origin{0.5f, -0.25f, 1.0f};
    const glm::vec3 ex = glm::normalize(glm::vec3(1, 1, 0)), ey = glm::normalize(glm::vec3(-1, 1, 2));
    const glm::vec2 offset{0.3f, -0.1f};
    glm::mat2 a = GetParam().a;
    glm::mat2 aInverse = glm::inverse(a);
    glm::vec3 dPdu = aInverse[0].x * ex + aInverse[0].y * ey;
    glm::vec3 dPdv = aInverse[1].x * ex + aInverse[1].y * ey;
    const glm::vec2 corners[][3] = {{{0, 0}, {1, 0}, {0, 1}}, {{0.2f, 0.3f}, {-0.5f, 0.9f}, {0.7f, -0.4f}}};
    for (const auto& xy : corners) {
        bool generalTriangle = &xy != &corners[0];
        glm::vec3 p[3];
        glm::vec2 uv[3];
        for (int i = 0; i < 3; ++i) {
            p[i] = origin + xy[i].x * ex + xy[i].y * ey;
            uv[i] = a * xy[i] + offset;
        }
        TriangleDerivatives d = triangleDerivatives(p[0], p[1], p[2], uv[0], uv[1], uv[2]);
        EXPECT_TRUE(near(d.dPdu, dPdu, 1e-5f * glm::length(dPdu))) << GetParam().name;
        EXPECT_TRUE(near(d.dPdv, dPdv, 1e-5f * glm::length(dPdv))) << GetParam().name;
        EXPECT_EQ(d.uvDeterminant < 0.0f, glm::determinant(a) < 0.0f) << "orientation, " << GetParam().name;
        // Must-fail twins, the real solve fed the uvs with u and v swapped (a flipped channel): its dP/du is
        // the true dP/dv and its orientation the opposite. (And the corners in another order, which a correct
        // solve does not notice: the check above is not one lucky corner.)
        glm::vec2 swapped[3];
        for (int i = 0; i < 3; ++i) swapped[i] = {uv[i].y, uv[i].x};
        TriangleDerivatives flipped = triangleDerivatives(p[0], p[1], p[2], swapped[0], swapped[1], swapped[2]);
        EXPECT_FALSE(near(flipped.dPdu, dPdu, 1e-2f * glm::length(dPdu))) << GetParam().name;
        EXPECT_NE(flipped.uvDeterminant < 0.0f, d.uvDeterminant < 0.0f) << GetParam().name;
        if (generalTriangle) {
            TriangleDerivatives rotated = triangleDerivatives(p[1], p[2], p[0], uv[1], uv[2], uv[0]);
            EXPECT_TRUE(near(rotated.dPdu, dPdu, 1e-5f * glm::length(dPdu))) << GetParam().name;
        }
    }
}

glm::mat2 rotation(float degrees) {
    float r = glm::radians(degrees);
    return {std::cos(r), std::sin(r), -std::sin(r), std::cos(r)};
}

INSTANTIATE_TEST_SUITE_P(
    Uvs, PlaneWithAffineUvs,
    ::testing::Values(AffineUvCase{"identity", glm::mat2(1.0f)}, AffineUvCase{"rotated", rotation(37.0f)},
                      AffineUvCase{"scaled", glm::mat2(3.0f, 0.0f, 0.0f, 0.25f)},
                      AffineUvCase{"sheared", glm::mat2(1.0f, 0.0f, 0.8f, 1.0f)},
                      AffineUvCase{"mirrored", glm::mat2(-1.0f, 0.0f, 0.0f, 1.0f)},
                      AffineUvCase{"all", rotation(-120.0f) * glm::mat2(-2.0f, 0.0f, 0.5f, 0.4f)}),
    [](const auto& testInfo) { return std::string(testInfo.param.name); });

TEST(DegenerateUv, CollinearIdenticalAndNaNUvsAreDegenerateTinyOnesAreNot) {
    EXPECT_TRUE(isDegenerateUv({0.1f, 0.1f}, {0.1f, 0.1f}, {0.1f, 0.1f}));
    EXPECT_TRUE(isDegenerateUv({0.0f, 0.0f}, {0.5f, 0.25f}, {1.0f, 0.5f}));
    EXPECT_TRUE(isDegenerateUv({0.0f, 0.0f}, {NAN, 0.25f}, {1.0f, 0.5f}));
    EXPECT_FALSE(isDegenerateUv({0.5f, 0.5f}, {0.5001f, 0.5f}, {0.5f, 0.5001f}));
    EXPECT_FALSE(isDegenerateUv({0.0f, 0.0f}, {1.0f, 0.0f}, {0.0f, 1.0f}));
}

} // namespace
} // namespace wrinkle
