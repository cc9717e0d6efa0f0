// Beyond the lecture: the displaced-surface oracle against surfaces worked out another way — constant
// heights are the plain quad and sphere moved down by s(1 - h) (renderReferenceQuad / -Sphere's analytic
// intersections), and a cliff's shadow is s / tan(elevation) long, by hand.
#include "core/displaced_surface.h"
#include "core/spaces.h"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

namespace wrinkle {
namespace {

ReferenceView obliqueView() {
    ReferenceView view;
    view.width = view.height = 64;
    view.camera.eye = {0.3f, -1.6f, 2.4f};
    view.light.position = {-1.0f, 1.5f, 2.0f};
    return view;
}

DisplacedHeight constantHeight(float h, float scale) {
    return {[h](glm::vec2) { return h; }, [](glm::vec2) { return glm::vec2(0.0f); }, scale};
}

// Largest channel difference over pixels both images cover, and how many those are.
float worstCovered(const ImageF& a, const ImageF& b, long long& covered) {
    float worst = 0.0f;
    covered = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            if (a.at(x, y, 3) == 0.0f || b.at(x, y, 3) == 0.0f) continue;
            ++covered;
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a.at(x, y, c) - b.at(x, y, c)));
        }
    return worst;
}

TEST(DisplacedSurface, ConstantHeightIsThePlainQuadMovedDown) {
    const float scale = 0.3f;
    for (float h : {1.0f, 0.5f, 0.0f}) {
        TexturedQuad moved;
        moved.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -scale * (1.0f - h)));
        ImageF analytic = renderReferenceQuad(obliqueView(), moved);
        DisplacedOptions options;
        options.shadows = false;
        ImageF marched = renderDisplacedQuad(obliqueView(), TexturedQuad{}, constantHeight(h, scale), options).colour;
        long long covered = 0;
        float worst = worstCovered(analytic, marched, covered);
        std::printf("h = %.1f: worst %.2e over %lld px\n", h, worst, covered);
        EXPECT_GT(covered, 64 * 64 / 4);
        EXPECT_LT(worst, 2e-4f) << "h = " << h; // measured 0 (h = 1), 2.1e-5, 3.8e-5: float rounding of the hit
    }
    // The twin: the other convention, P + s h N with the polygon at the bottom, would put black (h = 0) at the
    // polygon; the comparison above tells a surface s too high: white marched against the quad moved s down.
    TexturedQuad moved;
    moved.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -scale));
    DisplacedOptions options;
    options.shadows = false;
    ImageF inverted = renderDisplacedQuad(obliqueView(), TexturedQuad{}, constantHeight(1.0f, scale), options).colour;
    long long covered = 0;
    EXPECT_GT(worstCovered(renderReferenceQuad(obliqueView(), moved), inverted, covered), 0.01f);
}

TEST(DisplacedSurface, ConstantHeightIsTheSmallerSphere) {
    const float scale = 0.25f;
    ReferenceView view = obliqueView();
    view.camera.eye = {0.4f, 0.7f, 3.4f};
    for (float h : {1.0f, 0.0f}) {
        AnalyticSphere smaller;
        smaller.radius = 1.0f - scale * (1.0f - h);
        DisplacedOptions options;
        options.shadows = false;
        ImageF marched = renderDisplacedSphere(view, AnalyticSphere{}, constantHeight(h, scale), options).colour;
        long long covered = 0;
        float worst = worstCovered(renderReferenceSphere(view, smaller), marched, covered);
        std::printf("sphere h = %.1f: worst %.2e over %lld px\n", h, worst, covered);
        EXPECT_GT(covered, 400);
        EXPECT_LT(worst, 2e-4f) << "h = " << h; // measured 4.6e-5 and 4.7e-5
    }
}

TEST(DisplacedSurface, ACliffCastsAShadowOfDepthOverTanElevation) {
    // White (the top) for u < 0.5, black (scale below) beyond: a cliff along x = 0. Seen from straight above,
    // nearly orthographic; the light far off along -x at 45 degrees elevation: the shadow at the cliff's
    // foot is scale / tan(45) = scale long in x, a share scale / 1.0 of the low half's width.
    const float scale = 0.2f;
    DisplacedHeight cliff{[](glm::vec2 uv) { return uv.x < 0.5f ? 1.0f : 0.0f; },
                          [](glm::vec2) { return glm::vec2(0.0f); }, scale};
    ReferenceView view;
    view.width = view.height = 200;
    view.camera.eye = {0.0f, 0.0f, 200.0f};
    view.camera.fovYDegrees = 2.0f * glm::degrees(std::atan(1.0f / 200.0f)); // the 2-unit quad fills the image
    view.light.position = {-1000.0f, 0.0f, 1000.0f};
    DisplacedImage image = renderDisplacedQuad(view, TexturedQuad{}, cliff);
    long long low = 0, shadowed = 0, highShadowed = 0;
    for (int y = 0; y < view.height; ++y)
        for (int x = 0; x < view.width; ++x) {
            float v = image.visibility.at(x, y);
            if (v < 0.0f) continue;
            if (x >= view.width / 2) {
                ++low;
                shadowed += v < 0.5f;
            } else {
                highShadowed += v < 0.5f;
            }
        }
    double share = double(shadowed) / double(low);
    std::printf("cliff shadow share %.4f of the low half (by hand: %.4f)\n", share, double(scale));
    EXPECT_GT(low, 19000);
    EXPECT_NEAR(share, scale, 0.011); // measured 0.2000; a pixel column is 0.01 units
    EXPECT_EQ(highShadowed, 0);
}

} // namespace
} // namespace wrinkle
