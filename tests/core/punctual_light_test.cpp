// The CPU oracle's lights and tone maps against values worked out by hand from the KHR_lights_punctual text
// and the published tone-map code (checked again in plain Python double), each with a must-fail twin.
#include <cmath>

#include <gtest/gtest.h>

#include "core/punctual_light.h"
#include "core/tonemap.h"

namespace wrinkle {
namespace {

TEST(PunctualLight, RangeWindowByHand) {
    EXPECT_FLOAT_EQ(rangeAttenuation(2.0f, 0.0f), 0.25f);            // no range: 1/d^2
    EXPECT_FLOAT_EQ(rangeAttenuation(1.0f, 2.0f), 1.0f - 1.0f / 16.0f); // (1 - (1/2)^4) / 1
    EXPECT_FLOAT_EQ(rangeAttenuation(1.5f, 3.0f), (1.0f - 1.0f / 16.0f) / 2.25f);
    EXPECT_EQ(rangeAttenuation(2.0f, 2.0f), 0.0f); // zero at the range and beyond
    EXPECT_EQ(rangeAttenuation(3.0f, 2.0f), 0.0f);
}

TEST(PunctualLight, MustFailTwinRangeIgnored) {
    // 1.9 of a range of 2: the window leaves (1 - 0.95^4) = 0.185 of the inverse square; without it, all.
    const float windowed = (1.0f - std::pow(0.95f, 4.0f)) / (1.9f * 1.9f);
    EXPECT_NEAR(rangeAttenuation(1.9f, 2.0f), windowed, 1e-6f);
    EXPECT_GT(std::abs(rangeAttenuation(1.9f, 0.0f) - windowed), 0.2f);
}

TEST(PunctualLight, SpotConeByHand) {
    // inner 0, outer 60 degrees: scale 1 / (1 - 0.5) = 2, offset -1; t = 2 cd - 1, squared.
    const float outer = float(M_PI / 3.0);
    EXPECT_NEAR(spotAttenuation(1.0f, 0.0f, outer), 1.0f, 1e-6f);
    EXPECT_NEAR(spotAttenuation(0.75f, 0.0f, outer), 0.25f, 1e-6f);
    EXPECT_NEAR(spotAttenuation(0.5f, 0.0f, outer), 0.0f, 1e-6f);
    EXPECT_EQ(spotAttenuation(0.3f, 0.0f, outer), 0.0f);
    // Inside the inner cone: full.
    EXPECT_EQ(spotAttenuation(std::cos(0.1f), 0.2f, 0.4f), 1.0f);
}

TEST(PunctualLight, MustFailTwinSpotConeAsFullAngle) {
    // Reading 60 degrees as the full cone (30 from the axis) darkens cd = 0.75 (41 degrees) to nothing.
    EXPECT_NEAR(spotAttenuation(0.75f, 0.0f, float(M_PI / 3.0)), 0.25f, 1e-6f);
    EXPECT_GT(std::abs(spotAttenuation(0.75f, 0.0f, float(M_PI / 6.0)) - 0.25f), 0.2f);
}

TEST(PunctualLight, LightAtPointByHand) {
    PunctualLight point;
    point.type = LightType::Point;
    point.position = {0.0f, 0.0f, 2.0f};
    point.color = {1.0f, 0.5f, 0.25f};
    point.intensity = 4.0f; // cd: 4 / 2^2 = 1 lux
    LightAtPoint at = lightAt(point, glm::vec3(0.0f));
    EXPECT_NEAR(glm::length(at.radiance - glm::vec3(1.0f, 0.5f, 0.25f)), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(at.toLight - glm::vec3(0.0f, 0.0f, 1.0f)), 0.0f, 1e-6f);

    PunctualLight spot = point; // pointing down, outer 60 degrees; at x = sqrt(28)/3 the cosine is 2 / (8/3)
    spot.type = LightType::Spot;
    spot.direction = {0.0f, 0.0f, -1.0f};
    spot.innerConeAngle = 0.0f;
    spot.outerConeAngle = float(M_PI / 3.0);
    at = lightAt(spot, glm::vec3(std::sqrt(28.0f) / 3.0f, 0.0f, 0.0f));
    EXPECT_NEAR(at.radiance.r, 4.0f * (9.0f / 64.0f) * 0.25f, 1e-5f);

    PunctualLight sun;
    sun.type = LightType::Directional;
    sun.direction = {0.0f, -1.0f, 0.0f};
    sun.intensity = 3.0f; // lux, no attenuation anywhere
    at = lightAt(sun, glm::vec3(100.0f));
    EXPECT_NEAR(glm::length(at.toLight - glm::vec3(0.0f, 1.0f, 0.0f)), 0.0f, 1e-6f);
    EXPECT_NEAR(at.radiance.g, 3.0f, 1e-6f);
}

TEST(Tonemap, KhrPbrNeutralByHand) {
    // Below the knee: the colour less the 0.04 offset; the dark end: offset x - 6.25 x^2.
    EXPECT_NEAR(toneMapKhrPbrNeutral(glm::vec3(0.5f)).g, 0.46f, 1e-6f);
    EXPECT_NEAR(toneMapKhrPbrNeutral(glm::vec3(0.05f)).g, 0.015625f, 1e-6f);
    // Above: peak 1.96 -> 1 - 0.24^2 / (1.96 + 0.24 - 0.76) = 0.96.
    EXPECT_NEAR(toneMapKhrPbrNeutral(glm::vec3(2.0f)).r, 0.96f, 1e-6f);
    glm::vec3 c = toneMapKhrPbrNeutral({1.0f, 0.5f, 0.2f});
    EXPECT_NEAR(c.r, 0.869091f, 2e-6f);
    EXPECT_NEAR(c.g, 0.422529f, 2e-6f);
    EXPECT_NEAR(c.b, 0.154592f, 2e-6f);
}

TEST(Tonemap, AcesHillByHand) {
    EXPECT_NEAR(toneMapAces(glm::vec3(0.18f)).g, 0.105591f, 3e-6f);
    glm::vec3 c = toneMapAces({1.0f, 0.5f, 0.2f});
    EXPECT_NEAR(c.r, 0.636296f, 3e-6f);
    EXPECT_NEAR(c.g, 0.384356f, 3e-6f);
    EXPECT_NEAR(c.b, 0.162758f, 3e-6f);
    EXPECT_NEAR(toneMap(Tonemap::Aces, 2.0f, glm::vec3(1.0f)).r, 0.909014f, 3e-6f); // 1 x 2^2 = 4
}

TEST(Tonemap, MustFailTwinExposureIgnoredOrCurveSkipped) {
    const glm::vec3 c{1.0f, 0.5f, 0.2f};
    EXPECT_GT(std::abs(toneMap(Tonemap::None, 0.0f, c).r - 0.869091f), 0.1f);         // no curve
    EXPECT_GT(std::abs(toneMap(Tonemap::Aces, 0.0f, glm::vec3(1.0f)).r - 0.909014f), 0.1f); // exposure lost
    EXPECT_EQ(parseTonemap(tonemapName(Tonemap::KhrPbrNeutral)), Tonemap::KhrPbrNeutral);
}

} // namespace
} // namespace wrinkle
