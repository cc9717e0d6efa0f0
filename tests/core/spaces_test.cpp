// Slide "Space Transforms": world -> model moves and when lighting in model space is exact.
#include "core/spaces.h"
#include "core_test_util.h"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

namespace wrinkle {
namespace {

using test::near;

const glm::vec3 kAxis = glm::normalize(glm::vec3(1.0f, 2.0f, -0.5f));

TEST(Spaces, WorldToModelPointUndoesTheModelMatrix) {
    glm::mat4 m = modelMatrix({1.0f, -2.0f, 3.0f}, kAxis, 0.7f, {2.0f, 0.5f, 1.5f});
    glm::vec3 p{0.25f, -0.5f, 0.75f};
    EXPECT_TRUE(near(worldToModelPoint(m, transformPoint(m, p)), p, 1e-5f));
    glm::vec3 d{1.0f, 0.0f, -1.0f};
    EXPECT_TRUE(near(worldToModelDirection(m, transformDirection(m, d)), d, 1e-5f));
    // Must-fail twins, the neighbouring real functions swapped: a direction moved back as a point picks up
    // the translation, a point moved back as a direction loses it.
    EXPECT_FALSE(near(worldToModelPoint(m, transformDirection(m, d)), d, 0.1f));
    EXPECT_FALSE(near(worldToModelDirection(m, transformPoint(m, p)), p, 0.1f));
    // Points feel the translation, directions do not.
    EXPECT_TRUE(near(transformPoint(modelMatrix({1, 2, 3}), glm::vec3(0.0f)), glm::vec3(1, 2, 3), 1e-6f));
    EXPECT_TRUE(
        near(transformDirection(modelMatrix({1, 2, 3}), glm::vec3(0, 0, 1)), glm::vec3(0, 0, 1), 1e-6f));
}

struct RigidCase {
    const char* name;
    glm::mat4 m;
    bool rigid;
};

glm::mat4 withEntry(glm::mat4 m, int column, int row, float value) {
    m[column][row] = value;
    return m;
}

class RigidPredicate : public ::testing::TestWithParam<RigidCase> {};

TEST_P(RigidPredicate, TellsSimilaritiesFromEverythingElse) {
    EXPECT_EQ(isRigidWithUniformScale(GetParam().m), GetParam().rigid) << GetParam().name;
}

INSTANTIATE_TEST_SUITE_P(
    Matrices, RigidPredicate,
    ::testing::Values(RigidCase{"identity", glm::mat4(1.0f), true},
                      RigidCase{"rotation", modelMatrix({}, kAxis, 2.1f), true},
                      RigidCase{"rotationTranslation", modelMatrix({5, -3, 2}, kAxis, -0.4f), true},
                      RigidCase{"uniformScale", modelMatrix({1, 0, 0}, kAxis, 1.0f, glm::vec3(2.5f)), true},
                      RigidCase{"tinyUniformScale", modelMatrix({}, kAxis, 1.0f, glm::vec3(1e-3f)), true},
                      RigidCase{"reflection", modelMatrix({}, kAxis, 0.3f, {-1, 1, 1}), true},
                      RigidCase{"skewedColumn", withEntry(modelMatrix({}, kAxis, 0.3f), 0, 1, 0.2f), false},
                      RigidCase{"nonUniformScale", modelMatrix({}, kAxis, 0.3f, {1, 3, 1}), false},
                      RigidCase{"slightlyNonUniform", modelMatrix({}, kAxis, 0.3f, {1, 1.01f, 1}), false},
                      RigidCase{"shear", withEntry(glm::mat4(1.0f), 1, 0, 0.5f), false},
                      RigidCase{"projective", withEntry(glm::mat4(1.0f), 2, 3, -1.0f), false},
                      RigidCase{"zero", glm::mat4(0.0f), false},
                      RigidCase{"nan", withEntry(glm::mat4(1.0f), 0, 0, NAN), false}),
    [](const auto& testInfo) { return std::string(testInfo.param.name); });

TEST(RigidPredicate, ToleratesRoundingNoise) {
    glm::mat4 m = modelMatrix({1, 2, 3}, kAxis, 0.3f, glm::vec3(2.0f));
    m[0][1] += 1e-6f;
    EXPECT_TRUE(isRigidWithUniformScale(m));
    m[0][1] += 1e-2f;
    EXPECT_FALSE(isRigidWithUniformScale(m));
}

// N.L and N.V computed in model space (light and eye moved by M^-1) against world space.
float modelVersusWorldShadingError(const glm::mat4& m) {
    const glm::vec3 light{3.0f, 4.0f, 5.0f}, eye{0.0f, 1.0f, 6.0f};
    float worst = 0.0f;
    for (glm::vec3 n :
         {glm::vec3(0, 0, 1), glm::normalize(glm::vec3(1, 1, 1)), glm::normalize(glm::vec3(-1, 2, 0.5f))}) {
        glm::vec3 p = 0.8f * n; // a point on a sphere with that normal
        glm::vec3 pw = transformPoint(m, p);
        glm::vec3 nw = glm::normalize(normalMatrix(m) * n);
        float worldL = glm::dot(nw, glm::normalize(light - pw)),
              worldV = glm::dot(nw, glm::normalize(eye - pw));
        float modelL = glm::dot(n, glm::normalize(worldToModelPoint(m, light) - p));
        float modelV = glm::dot(n, glm::normalize(worldToModelPoint(m, eye) - p));
        worst = std::max({worst, std::abs(worldL - modelL), std::abs(worldV - modelV)});
    }
    return worst;
}

TEST(Spaces, ModelSpaceLightingIsExactForSimilaritiesOnly) {
    // Measured 2.4e-7, 1.2e-7 and 3e-8 (float rounding); the squashed twin below 0.367.
    EXPECT_LT(modelVersusWorldShadingError(modelMatrix({1, -2, 0.5f}, kAxis, 1.1f)), 1e-6f);
    EXPECT_LT(modelVersusWorldShadingError(modelMatrix({1, -2, 0.5f}, kAxis, 1.1f, glm::vec3(3.0f))), 1e-6f);
    EXPECT_LT(modelVersusWorldShadingError(modelMatrix({1, -2, 0.5f}, kAxis, 1.1f, {-2, 2, 2})), 1e-6f);
    // Must-fail twin: under a non-uniform scale the model-space answer is visibly wrong, and the predicate
    // knows.
    glm::mat4 squashed = modelMatrix({1, -2, 0.5f}, kAxis, 1.1f, {1, 3, 1});
    EXPECT_GT(modelVersusWorldShadingError(squashed), 0.25f);
    EXPECT_FALSE(isRigidWithUniformScale(squashed));
}

TEST(Spaces, NormalMatrixKeepsNormalsPerpendicularUnderNonUniformScale) {
    glm::mat4 m = modelMatrix({}, kAxis, 0.6f, {1, 4, 0.5f});
    glm::vec3 n = glm::normalize(glm::vec3(1, 1, 0)), t = glm::normalize(glm::vec3(1, -1, 0.3f));
    t = glm::normalize(t - n * glm::dot(n, t));
    glm::vec3 tw = glm::mat3(m) * t;
    EXPECT_NEAR(glm::dot(normalMatrix(m) * n, tw), 0.0f, 1e-5f); // measured 0
    // Must-fail twin: the normal moved as any other direction (transformDirection, i.e. by M itself) tilts
    // (measured cosine -0.88 to the moved tangent).
    EXPECT_GT(std::abs(glm::dot(glm::normalize(transformDirection(m, n)), glm::normalize(tw))), 0.5f);
}

TEST(Spaces, WorldSpaceBitangentNeedsTheReflectionSign) {
    glm::mat4 m = modelMatrix({}, kAxis, 0.6f, {-1.5f, 1.5f, 1.5f});
    EXPECT_EQ(reflectionSign(m), -1.0f);
    EXPECT_EQ(reflectionSign(modelMatrix({}, kAxis, 0.6f)), 1.0f);
    EXPECT_NEAR(uniformScale(m), 1.5f, 1e-5f);
    glm::vec3 n{0, 0, 1}, t{1, 0, 0};
    float w = 1.0f;
    glm::vec3 expected = glm::normalize(glm::mat3(m) * (glm::cross(n, t) * w)); // the model bitangent, moved
    glm::vec3 nw = glm::normalize(normalMatrix(m) * n), tw = glm::normalize(glm::mat3(m) * t);
    EXPECT_TRUE(near(glm::cross(nw, tw) * w * reflectionSign(m), expected, 1e-5f));
    EXPECT_FALSE(near(glm::cross(nw, tw) * w, expected, 1.0f)); // twin, the old rule: no sign, points away
    // Mirrored in two axes is a rotation (det > 0): no sign. A test of "any negative scale" would fail here.
    glm::mat4 twice = modelMatrix({}, kAxis, 0.6f, {-1.5f, -1.5f, 1.5f});
    EXPECT_EQ(reflectionSign(twice), 1.0f);
    EXPECT_TRUE(near(glm::cross(glm::normalize(normalMatrix(twice) * n), glm::normalize(glm::mat3(twice) * t)) * w *
                         reflectionSign(twice),
                     glm::normalize(glm::mat3(twice) * (glm::cross(n, t) * w)), 1e-5f));
}

} // namespace
} // namespace wrinkle
