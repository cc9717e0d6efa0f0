// Slide "Normal Mapping": range compression of normal-map texels, c = round((n + 1) * 127.5) and its inverse
// (DESIGN.md "Normal-map texels"), and the angular error 8 bits cost.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "core/height_to_normal.h"
#include "support/normal_map_math.h"

namespace wrinkle {
namespace {

using test::angleBetween;

constexpr double kPi = 3.14159265358979323846;
const double kWorst8 = worstQuantisationAngle(8);

TEST(NormalEncoding, EveryCodeSurvivesDecodeThenEncode) {
    for (int c = 0; c < 256; ++c) ASSERT_EQ(encodeNormal8(decodeNormal8(std::uint8_t(c))), c);
    for (int c = 0; c < 65536; ++c) ASSERT_EQ(encodeNormal16(decodeNormal16(std::uint16_t(c))), c);
    EXPECT_EQ(encodeNormal8(-1.0f), 0);
    EXPECT_EQ(encodeNormal8(0.0f), 128); // round(127.5) rounds half up
    EXPECT_EQ(encodeNormal8(1.0f), 255);
    EXPECT_EQ(encodeNormal16(1.0f), 65535); // the slide's (N+1.0)*255.0 would ask for 510 at n = 1
    // Must-fail twin: codes decoded at the wrong depth (8-bit codes through the 16-bit decoder) do not come
    // back: only code 0 (n = -1) survives.
    int lost = 0;
    for (int c = 0; c < 256; ++c) lost += encodeNormal8(decodeNormal16(std::uint16_t(c))) != c;
    EXPECT_EQ(lost, 255);
}

TEST(NormalEncoding, WorstCaseAngularErrorIsTheDerivedBound) {
    // Derived: each component is off by at most half a step (1/255 in n); the error vector is then at most
    // √3/255 long and the angle at most asin(√3/255) = 0.3892°.
    EXPECT_NEAR(kWorst8 * 180.0 / kPi, 0.389176, 1e-6);
    // Search for the worst case where it lives: x and y just off a code boundary, both ways, z free.
    double worst = 0.0, worstTruncating = 0.0;
    for (int cx = 0; cx < 255; ++cx)
        for (int cy = 0; cy < 255; ++cy)
            for (int side = 0; side < 4; ++side) {
                double x = (cx + 0.5) / 127.5 - 1.0 + ((side & 1) ? 1e-6 : -1e-6);
                double y = (cy + 0.5) / 127.5 - 1.0 + ((side & 2) ? 1e-6 : -1e-6);
                if (x * x + y * y >= 1.0) continue;
                glm::dvec3 n(x, y, std::sqrt(1.0 - x * x - y * y));
                glm::dvec3 coded(decodeNormal8(encodeNormal8(float(n.x))), decodeNormal8(encodeNormal8(float(n.y))),
                                 decodeNormal8(encodeNormal8(float(n.z))));
                worst = std::max(worst, angleBetween(n, coded));
                // The twin's input: the real encoder fed n half a code low, which is what truncating
                // instead of rounding does (floor(x) = round(x - 0.5)).
                auto truncated = [](double v) { return decodeNormal8(encodeNormal8(float(v - 1.0 / 255.0))); };
                worstTruncating = std::max(worstTruncating, angleBetween(n, {truncated(n.x), truncated(n.y), truncated(n.z)}));
            }
    RecordProperty("worst_8bit_error_deg", std::to_string(worst * 180.0 / kPi));
    EXPECT_LE(worst, kWorst8 * (1.0 + 1e-6));
    EXPECT_GE(worst, 0.97 * kWorst8); // the bound is tight, not just safe
    EXPECT_GT(worstTruncating, 1.3 * kWorst8); // must-fail twin (measured 1.414 x): truncation breaks the bound
    EXPECT_NEAR(worstQuantisationAngle(16), std::asin(std::sqrt(3.0) / 65535.0), 1e-12);
}

} // namespace
} // namespace wrinkle
