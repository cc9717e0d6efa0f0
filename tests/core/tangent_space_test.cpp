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
    // The slide's rows typed as GLM rows (the transpose) no longer maps P1 -> V1.
    glm::mat4 rowMajor = glm::transpose(triM(kP0, kP1, kP2, kN));
    EXPECT_FALSE(near(rowMajor * glm::vec4(1, 0, 0, 1), glm::vec4(kP1, 1.0f), 1e-3f));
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
        // Must-fail twin: T = e1 / du1, the "tangent is the first edge" shortcut, is wrong in general.
        glm::vec3 shortcut = (p[1] - p[0]) / (uv[1].x - uv[0].x);
        if (generalTriangle) {
            EXPECT_FALSE(near(shortcut, dPdu, 1e-2f * glm::length(dPdu))) << GetParam().name;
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
