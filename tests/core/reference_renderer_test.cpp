// The CPU oracle: closed-form pixels, exact silhouettes, model-matrix invariance, normal and height maps.
#include "core/error.h"
#include "core/reference_renderer.h"
#include "core/spaces.h"
#include "core_test_util.h"
#include "independent_brdf.h"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

namespace wrinkle {
namespace {

using test::near;

glm::vec3 rgbAt(const ImageF& image, int x, int y) {
    return {image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)};
}

// Odd size: the centre pixel's ray is the optical axis exactly. Light at the eye: head-on at the centre.
ReferenceView headOnView(Brdf brdf) {
    ReferenceView view;
    view.width = view.height = 65;
    view.camera.eye = {0, 0, 3};
    view.light.position = view.camera.eye;
    view.brdf = brdf;
    return view;
}

// Head-on (N = L = V = H), in closed form: not through shade(), which the oracle calls itself.
// Blinn-Phong: ambient*albedo + radiance (albedo / pi + ks (n + 8) / (8 pi)).
// Cook-Torrance: D = 1 / (pi a^2) with a = r^2, G = 1, F = F0: ambient*albedo + radiance ((1 - F0) albedo /
// pi + F0 / (4 pi a^2)).
glm::vec3 headOnColour(const ReferenceView& view) {
    const Material& m = view.material;
    const glm::vec3 ambient = view.light.ambient * m.baseColor;
    if (view.brdf == Brdf::BlinnPhong)
        return ambient + view.light.radiance * (m.baseColor / kShadingPi +
                                                m.specular * (m.shininess + 8.0f) / (8.0f * kShadingPi));
    const float a = m.roughness * m.roughness;
    return ambient + view.light.radiance * ((1.0f - kDielectricF0) * m.baseColor / kShadingPi +
                                            kDielectricF0 / (4.0f * kShadingPi * a * a));
}

TEST(ReferenceSphere, FacingPointIsAmbientPlusDiffusePlusPeakSpecular) {
    for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
        ReferenceView view = headOnView(brdf);
        ImageF image = renderReferenceSphere(view, {});
        EXPECT_TRUE(near(rgbAt(image, 32, 32), headOnColour(view), 1e-5f));
        EXPECT_EQ(image.at(32, 32, 3), 1.0f);
        // Must-fail twin: the oracle with the other BRDF (the wrong variant) misses this closed form.
        ReferenceView other = view;
        other.brdf = brdf == Brdf::BlinnPhong ? Brdf::CookTorrance : Brdf::BlinnPhong;
        EXPECT_FALSE(near(rgbAt(renderReferenceSphere(other, {}), 32, 32), headOnColour(view), 0.1f));
    }
}

TEST(ReferenceSphere, BackgroundIsTheSharedClearColourWithZeroCoverage) {
    ImageF image = renderReferenceSphere(headOnView(Brdf::BlinnPhong), {});
    EXPECT_TRUE(near(rgbAt(image, 0, 0), kBackgroundColor, 0.0f));
    EXPECT_EQ(image.at(0, 0, 3), 0.0f);
}

TEST(ReferenceSphere, CoverageIsTheExactSilhouette) {
    // A pixel is covered iff its ray is within asin(r / d) of the direction to the centre.
    ReferenceView view = headOnView(Brdf::BlinnPhong);
    AnalyticSphere sphere{{0.3f, -0.2f, 0.0f}, 0.8f, glm::mat4(1.0f)};
    ImageF image = renderReferenceSphere(view, sphere);
    glm::vec3 toCentre = sphere.centre - view.camera.eye;
    double limit = std::asin(double(sphere.radius) / double(glm::length(toCentre)));
    int covered = 0;
    for (int y = 0; y < view.height; ++y) {
        for (int x = 0; x < view.width; ++x) {
            Ray ray = pixelRay(view.camera, view.width, view.height, x, y);
            double angle = std::acos(double(glm::dot(ray.direction, glm::normalize(toCentre))));
            if (std::abs(angle - limit) < 1e-4) continue; // too close to the edge to call in float
            EXPECT_EQ(image.at(x, y, 3), angle < limit ? 1.0f : 0.0f) << x << "," << y;
            covered += angle < limit ? 1 : 0;
        }
    }
    EXPECT_EQ(covered, 1912); // both classes are checked: 1912 covered of 65 x 65 = 4225
}

TEST(ReferenceSphere, LambertFalloffMatchesTheHitPointsNormal) {
    // Diffuse only, light at the eye: colour = ambient*albedo + radiance*albedo/pi * N.L, with the hit point
    // found here independently in double precision.
    ReferenceView view = headOnView(Brdf::BlinnPhong);
    view.material.specular = 0.0f;
    ImageF image = renderReferenceSphere(view, {});
    int checked = 0;
    for (int x = 33; x < 64; x += 3) {
        Ray ray = pixelRay(view.camera, view.width, view.height, x, 32);
        glm::dvec3 o(ray.origin), d(ray.direction);
        double b = glm::dot(o, d), disc = b * b - (glm::dot(o, o) - 1.0);
        if (disc < 1e-6) continue;
        glm::dvec3 p = o + (-b - std::sqrt(disc)) * d;
        float nDotL = float(glm::dot(glm::normalize(p), glm::normalize(o - p)));
        glm::vec3 expected = view.light.ambient * view.material.baseColor +
                             view.light.radiance * view.material.baseColor / kShadingPi * nDotL;
        EXPECT_TRUE(near(rgbAt(image, x, 32), expected, 1e-4f)) << "x " << x;
        ++checked;
    }
    EXPECT_EQ(checked, 11); // every sampled pixel is on the sphere (none skipped at the rim)
}

// The hit point of a ray on the unit sphere at the origin, in double, or nothing.
bool hitUnitSphere(const Ray& ray, glm::dvec3& hit) {
    glm::dvec3 o(ray.origin), d = glm::normalize(glm::dvec3(ray.direction));
    double b = glm::dot(o, d), disc = b * b - (glm::dot(o, o) - 1.0);
    if (disc < 1e-6) return false;
    hit = o + (-b - std::sqrt(disc)) * d;
    return true;
}

TEST(ReferenceSphere, OffAxisPixelsMatchTheIndependentBrdfs) {
    // The light off the view axis, so that at every pixel L, V and H differ (G != 1, F != F0): each pixel
    // against tests/core/independent_brdf.h at the hit point found here in double.
    for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
        ReferenceView view = headOnView(brdf);
        view.light.position = {2.5f, 1.5f, 2.0f};
        ImageF image = renderReferenceSphere(view, {});
        ReferenceView mirrored = view; // twin: the light mirrored in x, a flipped axis
        mirrored.light.position.x = -view.light.position.x;
        ImageF twin = renderReferenceSphere(mirrored, {});
        double worst = 0.0, worstTwin = 0.0;
        int checked = 0;
        for (int y = 2; y < view.height; y += 5)
            for (int x = 2; x < view.width; x += 5) {
                glm::dvec3 p;
                if (!hitUnitSphere(pixelRay(view.camera, view.width, view.height, x, y), p)) continue;
                glm::dvec3 l = glm::dvec3(view.light.position) - p, v = glm::dvec3(view.camera.eye) - p;
                glm::dvec3 expected =
                    test::shadeIndependently(brdf, view.material, view.light.sample(), p, l, v).colour;
                worst = std::max(worst, glm::length(glm::dvec3(rgbAt(image, x, y)) - expected));
                worstTwin = std::max(worstTwin, glm::length(glm::dvec3(rgbAt(twin, x, y)) - expected));
                ++checked;
            }
        std::printf("%s: oracle vs independent BRDF, worst %.3g over %d pixels (twin, light mirrored: %.3g)\n",
                    brdf == Brdf::BlinnPhong ? "Blinn-Phong" : "Cook-Torrance", worst, checked, worstTwin);
        EXPECT_EQ(checked, 121); // the pixels of the 5-pixel grid that see the sphere
        // Measured: Blinn-Phong 3.2e-5 (float, colours up to 5), Cook-Torrance 5.5e-6; twins 6.0 and 1.4.
        EXPECT_LT(worst, brdf == Brdf::BlinnPhong ? 8e-5 : 2e-5);
        EXPECT_GT(worstTwin, 1.0);
    }
}

TEST(ReferenceSphere, RigidModelMatrixMovesTheSphereNotTheShading) {
    // Moving sphere, eye and light by one rigid motion (with uniform scale) must give the same picture.
    ReferenceView view = headOnView(Brdf::CookTorrance);
    view.light.position = {1.5f, 2.0f, 2.5f};
    ImageF reference = renderReferenceSphere(view, {});
    glm::mat4 motion = modelMatrix({0.5f, -1.0f, 2.0f}, {1, 1, 0}, 0.8f, glm::vec3(1.7f));
    ReferenceView moved = view;
    moved.camera.eye = transformPoint(motion, view.camera.eye);
    moved.camera.target = transformPoint(motion, view.camera.target);
    moved.camera.up = glm::normalize(transformDirection(motion, view.camera.up));
    moved.light.position = transformPoint(motion, view.light.position);
    ImageF image = renderReferenceSphere(moved, {glm::vec3(0.0f), 1.0f, motion});
    float worst = 0.0f;
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        worst = std::max(worst, std::abs(image.pixels[i] - reference.pixels[i]));
    EXPECT_LT(worst, 5e-4f); // measured 2.45e-4 (float: the moved camera's rays)
    // Twin: the sphere really moved (rendered with the original camera it is elsewhere).
    ImageF elsewhere = renderReferenceSphere(view, {glm::vec3(0.0f), 1.0f, motion});
    EXPECT_NE(elsewhere.at(32, 32, 3), 1.0f);
}

TEST(ReferenceSphere, NonRigidModelMatrixIsRefused) {
    EXPECT_THROW(renderReferenceSphere(headOnView(Brdf::BlinnPhong),
                                       {glm::vec3(0.0f), 1.0f, modelMatrix({}, {0, 1, 0}, 0.0f, {1, 2, 1})}),
                 Error);
}

TEST(ReferenceQuad, FlatQuadHeadOnIsTheClosedForm) {
    ReferenceView view = headOnView(Brdf::BlinnPhong);
    ImageF image = renderReferenceQuad(view, {});
    EXPECT_TRUE(near(rgbAt(image, 32, 32), headOnColour(view), 1e-5f));
    EXPECT_EQ(image.at(0, 0, 3), 0.0f); // the 2x2 quad at distance 3 does not reach the corners
}

TEST(ReferenceQuad, BackOfTheQuadIsNotDrawn) {
    ReferenceView view = headOnView(Brdf::BlinnPhong);
    view.camera.eye = {0, 0, -3};
    ImageF image = renderReferenceQuad(view, {});
    EXPECT_EQ(image.at(32, 32, 3), 0.0f);
}

// Light above the quad (+Y, toward the image top): a normal tilted toward the bitangent faces it.
float brightnessWithTangentNormal(glm::vec3 tangentNormal) {
    ReferenceView view = headOnView(Brdf::BlinnPhong);
    view.material.specular = 0.0f;
    view.light.position = {0, 3, 0.5f};
    ImageF image =
        renderReferenceQuad(view, {2.0f, glm::mat4(1.0f), [=](glm::vec2) { return tangentNormal; }});
    return image.at(32, 32, 0);
}

TEST(ReferenceQuad, TangentSpaceYPointsTowardTheImageTop) {
    float flat = brightnessWithTangentNormal({0, 0, 1});
    // Measured: flat 0.150, tilted toward +Y 0.646 (+0.50), toward -Y 0.024 (-0.13).
    EXPECT_GT(brightnessWithTangentNormal(glm::normalize(glm::vec3(0, 1, 1))), flat + 0.4f);
    // Must-fail twin: a flipped bitangent (-Y) turns the same bump away from the light: lit from below.
    EXPECT_LT(brightnessWithTangentNormal(glm::normalize(glm::vec3(0, -1, 1))), flat - 0.1f);
}

TEST(ReferenceQuad, SmallVIsTheTopOfTheImageSmallUTheLeft) {
    ReferenceView view = headOnView(Brdf::BlinnPhong);
    glm::vec3 tilted = glm::normalize(glm::vec3(0.5f, 0.5f, 1.0f));
    TexturedQuad quad{2.0f, glm::mat4(1.0f),
                      [&](glm::vec2 uv) { return uv.x < 0.5f && uv.y < 0.5f ? tilted : glm::vec3(0, 0, 1); }};
    ImageF image = renderReferenceQuad(view, quad);
    ImageF flat = renderReferenceQuad(view, {});
    EXPECT_NE(image.at(25, 25, 0), flat.at(25, 25, 0)); // top-left: uv (< 0.5, < 0.5)
    EXPECT_EQ(image.at(40, 25, 0), flat.at(40, 25, 0)); // top-right
    EXPECT_EQ(image.at(25, 40, 0), flat.at(25, 40, 0)); // bottom-left
}

TEST(ReferenceQuad, HeightRampsGiveTheirAnalyticNormals) {
    const float size = 2.0f, slope = 0.6f;
    TangentNormalFn alongU = tangentNormalFromHeight([=](glm::vec2 uv) { return slope * uv.x; }, size);
    TangentNormalFn alongV = tangentNormalFromHeight([=](glm::vec2 uv) { return slope * uv.y; }, size);
    // h rises with u = with +x: the normal leans to -x. h rises with v = toward the image bottom (-y): the
    // normal leans to +y, toward the top.
    EXPECT_TRUE(near(alongU({0.3f, 0.6f}), glm::normalize(glm::vec3(-slope / size, 0, 1)), 1e-4f));
    EXPECT_TRUE(near(alongV({0.3f, 0.6f}), glm::normalize(glm::vec3(0, slope / size, 1)), 1e-4f));
    // Must-fail twin: the real code on the OpenGL uv origin (the height read at v' = 1 - v) leans the other
    // way: every bump lit from below.
    TangentNormalFn openGl = tangentNormalFromHeight([=](glm::vec2 uv) { return slope * (1.0f - uv.y); }, size);
    EXPECT_FALSE(near(openGl({0.3f, 0.6f}), glm::normalize(glm::vec3(0, slope / size, 1)), 1e-2f));
}

TEST(ReferenceQuad, HeightFunctionAndItsExactNormalMapRenderAlike) {
    // Bump mapping from a height and normal mapping with its exact normals must agree (DESIGN.md).
    const float size = 2.0f, amplitude = 0.05f, k = 2.0f * glm::pi<float>() * 3.0f;
    HeightFn height = [=](glm::vec2 uv) { return amplitude * std::sin(k * uv.x) * std::cos(k * uv.y); };
    TangentNormalFn exact = [=](glm::vec2 uv) {
        float dhdu = amplitude * k * std::cos(k * uv.x) * std::cos(k * uv.y);
        float dhdv = -amplitude * k * std::sin(k * uv.x) * std::sin(k * uv.y);
        return glm::normalize(glm::vec3(-dhdu / size, dhdv / size, 1.0f)); // d/dy = -d/dv / size
    };
    ReferenceView view = headOnView(Brdf::CookTorrance);
    view.light.position = {1, 2, 2};
    ImageF bumped = renderReferenceQuad(view, {size, glm::mat4(1.0f), tangentNormalFromHeight(height, size)});
    ImageF mapped = renderReferenceQuad(view, {size, glm::mat4(1.0f), exact});
    float worst = 0.0f;
    for (std::size_t i = 0; i < bumped.pixels.size(); ++i)
        worst = std::max(worst, std::abs(bumped.pixels[i] - mapped.pixels[i]));
    // Must-fail twin: the exact map read with its green flipped (the DirectX convention).
    TangentNormalFn flipped = [=](glm::vec2 uv) { return exact(uv) * glm::vec3(1, -1, 1); };
    ImageF wrong = renderReferenceQuad(view, {size, glm::mat4(1.0f), flipped});
    ImageF flat = renderReferenceQuad(view, {});
    float worstFlipped = 0.0f, worstFlat = 0.0f;
    for (std::size_t i = 0; i < bumped.pixels.size(); ++i) {
        worstFlipped = std::max(worstFlipped, std::abs(wrong.pixels[i] - mapped.pixels[i]));
        worstFlat = std::max(worstFlat, std::abs(flat.pixels[i] - mapped.pixels[i]));
    }
    EXPECT_LT(worst, 1.5e-4f);      // measured 6.8e-5: the height's central differences, O(uvStep^2)
    EXPECT_GT(worstFlipped, 0.5f);  // measured 0.84
    EXPECT_GT(worstFlat, 0.3f);     // measured 0.56: the bumps show
}

} // namespace
} // namespace wrinkle
