// Beyond the lecture: the README's parallax curve — each parallax mode's and plain normal mapping's error
// against the exact displaced surface over view angle, and parallax occlusion mapping's over its layer count,
// on the plane and on a sphere (parallax_error.csv in the test's output folder; scripts/parallax_curve.sh plots it).
// A measurement, not a CI test: DISABLED_, run by the script with --gtest_also_run_disabled_tests (3.2 s on the
// loaded 2-core machine: 2.2 s for 44 plane renders and 6 oracle images, 1.0 s for the sphere). CI already holds
// its one claim point with bounds and must-fail twins (Parallax.At70Degrees...: 70 degrees, 4 layers, no offset
// limit); the sweep's other points would add 7 % to the suite's time and no twin. Its claims are still asserted
// when it runs.
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "gpu/gpu_fixture.h"
#include "gpu/parallax_scenes.h"
#include "support/test_env.h"

namespace wrinkle::test {

class ParallaxCurve : public GpuTest {
  protected:
    double error(const Image8& exact, const render::Scene& scene, const render::DrawSettings& settings, int size) {
        Image8 gpu = render(scene, settings, size, size);
        auto m = compare::compareImages(exact, gpu, compare::interiorMask(exact, gpu, 1));
        EXPECT_GT(m.pixels, size * size / 16) << settings.mode; // 80 degrees: a thin trapezoid
        return m.meanAbs;
    }
};

TEST_F(ParallaxCurve, DISABLED_ErrorAgainstTheDisplacedPlaneOverViewAngleAndLayers) {
    std::ofstream csv(outputDir("ParallaxCurve") / "parallax_error.csv");
    csv << "scene,view_degrees,mode,steps,mean_abs\n";
    const char* modes[] = {"normalmap-tangent", "parallax", "parallax-steep", "parallax-occlusion"};
    for (float degrees : {0.0f, 30.0f, 50.0f, 60.0f, 70.0f, 80.0f}) {
        ParallaxCase c;
        c.viewDegrees = degrees;
        Image8 exact = encodeSrgb8(displacedPlane(c, Brdf::BlinnPhong).colour);
        render::Scene scene = parallaxScene(c);
        double normalMapped = 0.0, occlusion = 0.0;
        for (const char* mode : modes) {
            double e = error(exact, scene, {mode, Brdf::BlinnPhong, "none"}, c.imageSize);
            csv << "plane," << degrees << "," << mode << ",8-32," << e << "\n";
            std::printf("plane %2.0f deg %-20s %.3f\n", degrees, mode, e);
            (std::string(mode) == "normalmap-tangent" ? normalMapped : occlusion) = e;
        }
        if (degrees >= 50.0f) {
            EXPECT_LT(occlusion, normalMapped) << degrees << " degrees";
        }
        if (degrees != 70.0f && degrees != 80.0f) continue;
        double fewest = 0.0, most = 0.0;
        for (int steps : {4, 8, 16, 32, 64}) {
            render::DrawSettings settings{"parallax-occlusion", Brdf::BlinnPhong, "none"};
            settings.pomSteps = {steps, steps};
            double e = error(exact, scene, settings, c.imageSize);
            csv << "plane," << degrees << ",parallax-occlusion," << steps << "," << e << "\n";
            std::printf("plane %2.0f deg parallax-occlusion, %2d layers: %.3f\n", degrees, steps, e);
            (steps == 4 ? fewest : most) = e;
        }
        EXPECT_LT(most, fewest) << "64 layers did not improve on 4 at " << degrees << " degrees";
    }
}

TEST_F(ParallaxCurve, DISABLED_ErrorAgainstTheDisplacedSphere) {
    // The sphere's uv stretches texels (2:1 at the equator), so no normal map is the displaced sphere's
    // normal: the oracle shades its exact hits with the map's normal, and the error left is where the hit is.
    ParallaxCase c;
    c.heightScale = 0.06f;
    c.textureSize = 512;
    const float strength = 16.0f;
    render::Scene scene = parallaxScene(c);
    scene.camera.eye = {0.0f, 0.9f, 3.1f};
    scene.objects[0].mesh = std::make_shared<Mesh>(makeUvSphere(192, 96));
    scene.objects[0].maps.normal = std::make_shared<Image8>(makePatternNormalMap(c.pattern, c.textureSize, strength));
    DisplacedOptions options;
    options.shadingNormal = [&](glm::vec2 uv) { return patternNormal(c.pattern, uv, c.textureSize, strength); };
    Image8 exact = encodeSrgb8(
        renderDisplacedSphere(referenceViewOf(scene, Brdf::BlinnPhong, c.imageSize), AnalyticSphere{}, displacedHeight(c),
                              options).colour);
    std::ofstream csv(outputDir("ParallaxCurveSphere") / "parallax_error_sphere.csv");
    csv << "scene,mode,mean_abs\n";
    double normalMapped = 0.0, occlusion = 0.0;
    for (const char* mode : {"normalmap-tangent", "parallax", "parallax-steep", "parallax-occlusion"}) {
        double e = error(exact, scene, {mode, Brdf::BlinnPhong, "none"}, c.imageSize);
        csv << "sphere," << mode << "," << e << "\n";
        std::printf("sphere %-20s %.3f\n", mode, e);
        (std::string(mode) == "normalmap-tangent" ? normalMapped : occlusion) = e;
    }
    EXPECT_LT(occlusion, normalMapped);
}

} // namespace wrinkle::test
