// The GPU against the exact CPU oracle (src/core/reference_renderer.h): per-fragment lighting converges to
// the ray-cast sphere, per-vertex lighting's error falls with tessellation ("Fast but Inaccurate — Needs
// finer tessellation"), a normal-mapped quad matches per-pixel CPU shading, and lighting in model space is
// exact for rigid motions (slide "Space Transforms"). Each has a must-fail twin.
#include <cmath>
#include <fstream>
#include <memory>

#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "core/procedural.h"
#include "core/procedural_textures.h"
#include "core/reference_renderer.h"
#include "core/spaces.h"
#include "core/srgb.h"
#include "gpu/gpu_fixture.h"
#include "gpu/reference_view.h"
#include "support/test_env.h"

namespace wrinkle::test {
namespace {

constexpr int kSize = 160;

Material oracleMaterial() {
    Material m;
    m.baseColor = {0.6f, 0.45f, 0.3f};
    m.specular = 0.4f;
    m.shininess = 32.0f;
    m.roughness = 0.45f;
    return m;
}

render::Scene oracleScene(std::shared_ptr<Mesh> mesh) {
    render::Scene scene;
    scene.camera.eye = {0.4f, 0.7f, 3.4f};
    scene.light.position = {2.0f, 2.5f, 3.0f};
    scene.light.intensity = 2.2f;
    scene.ambient = glm::vec3(0.03f);
    render::SceneObject object;
    object.mesh = std::move(mesh);
    object.material = oracleMaterial();
    scene.objects.push_back(std::move(object));
    return scene;
}

ReferenceView referenceView(const render::Scene& scene, Brdf brdf) { return referenceViewOf(scene, brdf, kSize); }

} // namespace

class Oracle : public GpuTest {
  protected:
    compare::Metrics versusSphere(int rings, const std::string& mode, Brdf brdf, const std::string& variant = "none") {
        render::Scene scene = oracleScene(std::make_shared<Mesh>(makeUvSphere(2 * rings, rings)));
        Image8 exact = encodeSrgb8(renderReferenceSphere(referenceView(scene, brdf), {}));
        Image8 gpu = render(scene, {mode, brdf, variant}, kSize, kSize);
        return compare::compareImages(exact, gpu, compare::interiorMask(exact, gpu, 1));
    }
};

TEST_F(Oracle, FragmentLightingMatchesTheRayCastSphere) {
    for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
        auto m = versusSphere(256, "fragment", brdf);
        std::printf("fragment vs exact sphere, %s: %s\n", render::brdfName(brdf).c_str(), compare::describe(m).c_str());
        // Measured 0.083 mean, max 1 for both BRDFs (8-bit rounding of the same value on two paths).
        EXPECT_LE(m.meanAbs, 0.15) << compare::describe(m);
        EXPECT_LE(m.maxAbs, 1.0) << compare::describe(m);
        EXPECT_GT(m.pixels, kSize * kSize / 3);
    }
}

TEST_F(Oracle, MustFailTwinUnnormalisedFragmentVectorsMissTheSphere) {
    auto m = versusSphere(256, "fragment", Brdf::BlinnPhong, "no-fragment-normalize");
    EXPECT_GT(m.meanAbs, 0.15) << "the oracle's own bound passes the wrong way: " << compare::describe(m);
    EXPECT_GT(m.meanAbs, 4.0) << compare::describe(m);
}

TEST_F(Oracle, PerVertexErrorFallsWithTessellation) {
    std::ofstream curve(outputDir("PerVertexErrorCurve") / "vertex_error_vs_tessellation.csv");
    curve << "rings,brdf,mean_abs,max_abs\n";
    for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
        double previous = 1e9;
        for (int rings : {8, 16, 32, 64, 128}) {
            auto m = versusSphere(rings, "vertex", brdf);
            curve << rings << "," << render::brdfName(brdf) << "," << m.meanAbs << "," << m.maxAbs << "\n";
            std::printf("vertex, %3d rings, %s: mean %.3f max %.0f\n", rings, render::brdfName(brdf).c_str(),
                        m.meanAbs, m.maxAbs);
            EXPECT_LT(m.meanAbs, previous) << rings << " rings did not improve on the coarser sphere";
            previous = m.meanAbs;
        }
        // And per-fragment lighting on the coarsest of them already beats per-vertex on the finest.
        EXPECT_LT(versusSphere(8, "fragment", brdf).meanAbs, versusSphere(8, "vertex", brdf).meanAbs);
    }
}

TEST_F(Oracle, NormalMappedQuadMatchesPerPixelCpuShading) {
    const int textureSize = 512;
    const float strength = 24.0f;
    render::Scene scene = oracleScene(std::make_shared<Mesh>(makePlane(1)));
    scene.camera.eye = {0.0f, -0.6f, 2.8f};
    scene.light.position = {-1.0f, 1.5f, 2.0f};
    render::MaterialMaps& maps = scene.objects[0].maps;
    maps.normal = std::make_shared<Image8>(makePatternNormalMap(Pattern::Sine, textureSize, strength));
    TexturedQuad quad;
    quad.tangentNormal = [&](glm::vec2 uv) { return patternNormal(Pattern::Sine, uv, textureSize, strength); };
    for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
        Image8 exact = encodeSrgb8(renderReferenceQuad(referenceView(scene, brdf), quad));
        for (const char* mode : {"normalmap-tangent", "normalmap-object"}) {
            Image8 gpu = render(scene, {mode, brdf, "none"}, kSize, kSize);
            auto m = compare::compareImages(exact, gpu, compare::interiorMask(exact, gpu, 1));
            std::printf("%s vs CPU quad, %s: %s\n", mode, render::brdfName(brdf).c_str(), compare::describe(m).c_str());
            // Measured: Blinn-Phong 0.54 mean, max 5 (the 512-texel map vs the analytic normal at a sharp
            // highlight); Cook-Torrance 0.19, max 2.
            EXPECT_LE(m.meanAbs, brdf == Brdf::BlinnPhong ? 0.8 : 0.3) << compare::describe(m);
            EXPECT_LE(m.maxAbs, brdf == Brdf::BlinnPhong ? 8.0 : 4.0) << compare::describe(m);
            EXPECT_GT(m.pixels, kSize * kSize / 2);
            Image8 flipped = render(scene, {mode, brdf, "flip-green"}, kSize, kSize);
            auto twin = compare::compareImages(exact, flipped, compare::interiorMask(exact, flipped, 1));
            EXPECT_GT(twin.meanAbs, 3.0) << "flip-green passed the oracle: " << compare::describe(twin);
        }
    }
}

TEST_F(Oracle, LightingInModelSpaceIsExactForRigidMotions) {
    glm::mat4 model = modelMatrix({0.3f, -0.2f, -0.4f}, glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)), 0.9f,
                                  glm::vec3(0.8f));
    ASSERT_TRUE(isRigidWithUniformScale(model));
    Mesh mesh = makeTorus(96, 48);
    Mesh moved = mesh;
    for (Vertex& v : moved.vertices) {
        v.position = transformPoint(model, v.position);
        v.normal = glm::normalize(normalMatrix(model) * v.normal);
        v.tangent = glm::vec4(glm::normalize(transformDirection(model, glm::vec3(v.tangent))), v.tangent.w);
    }
    render::Scene transformed = oracleScene(std::make_shared<Mesh>(mesh));
    transformed.objects[0].model = model;
    render::Scene pretransformed = oracleScene(std::make_shared<Mesh>(moved));
    // The twin: a renderer that forgot to move the light into model space (it lights with the world
    // position as if it were a model-space one) — emulated by pre-applying M to the light.
    render::Scene forgotten = transformed;
    forgotten.light.position = transformPoint(model, transformed.light.position);
    for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
        Image8 a = render(transformed, {"fragment", brdf, "none"}, kSize, kSize);
        Image8 b = render(pretransformed, {"fragment", brdf, "none"}, kSize, kSize);
        Image8 c = render(forgotten, {"fragment", brdf, "none"}, kSize, kSize);
        auto same = compare::compareImages(b, a, compare::interiorMask(a, b, 1));
        auto twin = compare::compareImages(b, c, compare::interiorMask(b, c, 1));
        std::printf("model-space vs pre-transformed, %s: %s\n", render::brdfName(brdf).c_str(),
                    compare::describe(same).c_str());
        // Measured 0.000 mean, max 1 (one pixel of 7236).
        EXPECT_LE(same.meanAbs, 0.01) << compare::describe(same);
        EXPECT_LE(same.maxAbs, 1.0) << compare::describe(same);
        EXPECT_GT(same.pixels, 4000);
        EXPECT_GT(twin.meanAbs, 3.0) << "forgetting M^-1 went unnoticed: " << compare::describe(twin);
    }
}

} // namespace wrinkle::test
