// Slide "Illumination models" — the global models "all need a normal vector at the illumination point".
// The GPU ray tracer (shaders/raytrace.comp) against the CPU one (core/ray_tracer.h) on sphere, plane and cube
// scenes with cast shadows and normal maps; and, with shadows and bounces off, against the rasteriser's
// `fragment` and `normalmap-tangent`: a ray hit is shaded with the very normal the rasteriser interpolates and
// perturbs. Every comparison has a twin that runs the mode through a real wrong-way variant.
#include <cmath>
#include <memory>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "core/procedural.h"
#include "core/procedural_textures.h"
#include "core/ray_tracer.h"
#include "core/srgb.h"
#include "gpu/gpu_fixture.h"
#include "io/image_io.h"
#include "render/trace_geometry.h"
#include "support/test_env.h"

namespace wrinkle::test {
namespace {

constexpr int kSize = 96;

enum class Shape { Sphere, Plane, Cube };

Mesh shapeMesh(Shape shape) {
    switch (shape) {
    case Shape::Sphere: return makeUvSphere(64, 32);
    case Shape::Plane: return makePlane(8, 1.8f);
    case Shape::Cube: return makeCube(0.6f);
    }
    return {};
}

// The shape (normal-mapped and textured) above a ground plane it shadows, or alone.
render::Scene tracedScene(Shape shape, bool ground, bool normalMap = true) {
    render::Scene scene;
    // High enough that the cube's top face is not seen edge-on: every texture stays magnified (the CPU
    // reads level 0; the GPU's primary hits take the rasteriser's footprint, which is then below a texel).
    scene.camera.eye = {0.9f, 2.0f, 3.2f};
    scene.camera.target = {0.0f, -0.2f, 0.0f};
    scene.light.position = {2.5f, 4.0f, 1.0f}; // from the side: the cast shadows fall where the camera sees them
    scene.light.intensity = 2.5f;
    render::SceneObject object;
    object.mesh = std::make_shared<Mesh>(shapeMesh(shape));
    object.material.baseColor = {0.8f, 0.75f, 0.7f};
    object.material.shininess = 24.0f;
    object.material.specular = 0.3f;
    object.material.metallic = 0.2f;
    // 16-texel maps: magnified at this size (level 0, what the CPU reads), even on the cube seen askew.
    object.maps.baseColor = std::make_shared<Image8>(makePatternAlbedo(Pattern::Sine, 16));
    if (normalMap) object.maps.normal = std::make_shared<Image8>(makePatternNormalMap(Pattern::Sine, 16, 3.0f));
    if (shape == Shape::Plane) // tilted toward the camera and the light
        object.model = glm::rotate(glm::mat4(1.0f), glm::radians(-35.0f), glm::vec3(1.0f, 0.0f, 0.0f));
    if (shape == Shape::Cube)
        object.model = glm::rotate(glm::mat4(1.0f), glm::radians(30.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    scene.objects.push_back(object);
    if (ground) {
        render::SceneObject floor;
        floor.mesh = std::make_shared<Mesh>(makePlane(4, 8.0f));
        floor.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -1.1f, 0.0f)) *
                      glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1.0f, 0.0f, 0.0f));
        floor.material.baseColor = {0.5f, 0.55f, 0.6f};
        floor.material.specular = 0.1f;
        scene.objects.push_back(floor);
    }
    return scene;
}

const char* name(Shape s) { return s == Shape::Sphere ? "sphere" : s == Shape::Plane ? "plane" : "cube"; }

} // namespace

class RayTracing : public GpuTest {
  protected:
    Image8 cpuTrace(const render::Scene& scene, Brdf brdf, int bounces = 2, bool shadows = true) {
        TraceScene traced = render::makeTraceScene(scene);
        TraceOptions options;
        options.brdf = brdf;
        options.bounces = bounces;
        options.shadows = shadows;
        return encodeSrgb8(traceImage(traced, kSize, kSize, options));
    }
    // Both images are kept (test-output/RayTracing/) for a look when a bound fails.
    compare::Metrics versus(const Image8& a, const Image8& b) {
        static int pair = 0;
        static const auto dir = outputDir("RayTracing"); // made (emptied) once per run
        io::writeImage(dir / (std::to_string(pair) + "-a.png"), a);
        io::writeImage(dir / (std::to_string(pair++) + "-b.png"), b);
        return compare::compareImages(a, b, compare::interiorMask(a, b, 1));
    }
};

TEST_F(RayTracing, GpuRaytraceMatchesTheCpuRayTracer) {
    for (Shape shape : {Shape::Sphere, Shape::Plane, Shape::Cube}) {
        render::Scene scene = tracedScene(shape, true);
        for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
            Image8 cpu = cpuTrace(scene, brdf);
            auto m = versus(cpu, render(scene, {"raytrace", brdf, "none"}, kSize, kSize));
            std::printf("raytrace GPU vs CPU, %s %s: %s\n", name(shape), render::brdfName(brdf).c_str(),
                        compare::describe(m).c_str());
            // Measured 0.19-0.30 (sphere, plane), 0.84-0.90 (cube: its edges, float against double).
            EXPECT_LE(m.meanAbs, 1.0) << name(shape) << " " << compare::describe(m);
            EXPECT_GT(m.pixels, kSize * kSize / 2);
            // Twins: the GPU without shadow rays, and with the normal map ignored at hits.
            auto noShadows = versus(cpu, render(scene, {"raytrace", brdf, "no-shadows"}, kSize, kSize));
            auto flat = versus(cpu, render(scene, {"raytrace", brdf, "ignore-normalmap"}, kSize, kSize));
            std::printf("  twins: no-shadows %s; ignore-normalmap %s\n", compare::describe(noShadows).c_str(),
                        compare::describe(flat).c_str());
            // Measured: no-shadows 13.8-32.8, ignore-normalmap 9.4-21.4.
            EXPECT_GT(noShadows.meanAbs, 5.0) << name(shape) << " " << compare::describe(noShadows);
            EXPECT_GT(flat.meanAbs, 5.0) << name(shape) << " " << compare::describe(flat);
        }
    }
}

// The slide's point, measured: where no global effect applies (shadow rays and bounces off), a ray-traced
// primary hit is shaded exactly as the rasteriser shades the fragment at that pixel centre: the same
// interpolated N, the same normal map through the same TBN, the same texture footprint (textureGrad with
// the neighbouring pixels' uv).
TEST_F(RayTracing, PrimaryHitsShadeLikeTheRasteriser) {
    for (Shape shape : {Shape::Sphere, Shape::Plane, Shape::Cube}) {
        render::Scene mapped = tracedScene(shape, true), unmapped = tracedScene(shape, true, false);
        render::Scene alone = tracedScene(shape, false); // nothing to cast a shadow on
        for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
            render::DrawSettings local{"raytrace", brdf, "no-shadows"};
            local.bounces = 0;
            auto tangent = versus(render(mapped, {"normalmap-tangent", brdf, "none"}, kSize, kSize),
                                  render(mapped, local, kSize, kSize));
            auto object = versus(render(mapped, {"normalmap-object", brdf, "none"}, kSize, kSize),
                                 render(mapped, local, kSize, kSize));
            auto fragment = versus(render(unmapped, {"fragment", brdf, "none"}, kSize, kSize),
                                   render(unmapped, local, kSize, kSize));
            // What the normal-mapped residual is: the rasteriser's own texture filtering. The CPU tracer's exact
            // bilinear read differs from normalmap-tangent as much as the GPU tracer does (measured 0.64-1.29).
            auto cpu = versus(render(mapped, {"normalmap-tangent", brdf, "none"}, kSize, kSize),
                              cpuTrace(mapped, brdf, 0, false));
            std::printf("raytrace (no shadows, no bounces) vs raster, %s %s: normalmap-tangent %s; normalmap-object "
                        "%s; fragment %s; the CPU tracer vs normalmap-tangent %s\n", name(shape),
                        render::brdfName(brdf).c_str(), compare::describe(tangent).c_str(),
                        compare::describe(object).c_str(), compare::describe(fragment).c_str(),
                        compare::describe(cpu).c_str());
            // Measured: fragment 0.11-0.21; normalmap-tangent and -object 0.65-0.82 (sphere), 0.80-1.16 (plane,
            // cube: lavapipe's fragment-stage filtering of the 8-bit map, see `cpu` above).
            EXPECT_LE(fragment.meanAbs, 1.0) << name(shape) << " " << compare::describe(fragment);
            EXPECT_LE(tangent.meanAbs, 1.5) << name(shape) << " " << compare::describe(tangent);
            EXPECT_LE(object.meanAbs, 1.5) << name(shape) << " " << compare::describe(object);
            EXPECT_GT(tangent.pixels, kSize * kSize / 2);
            EXPECT_GT(fragment.pixels, kSize * kSize / 2);
            // Twins: the full ray tracer (shadows, bounces); and, alone, the normal map ignored at hits.
            auto global = versus(render(mapped, {"normalmap-tangent", brdf, "none"}, kSize, kSize),
                                 render(mapped, {"raytrace", brdf, "none"}, kSize, kSize));
            render::DrawSettings flat{"raytrace", brdf, "ignore-normalmap"};
            flat.bounces = 0;
            auto ignored = versus(render(alone, {"normalmap-tangent", brdf, "none"}, kSize, kSize),
                                  render(alone, flat, kSize, kSize));
            std::printf("  twins: shadows + bounces %s; ignore-normalmap %s\n", compare::describe(global).c_str(),
                        compare::describe(ignored).c_str());
            // Measured: shadows + bounces 17.7-32.8, ignore-normalmap 25.7-49.1.
            EXPECT_GT(global.meanAbs, 8.0) << name(shape) << " " << compare::describe(global);
            EXPECT_GT(ignored.meanAbs, 10.0) << name(shape) << " " << compare::describe(ignored);
            EXPECT_GT(ignored.pixels, kSize * kSize / 8);
        }
    }
}

} // namespace wrinkle::test
