// Slide "Illumination models" (global): the path tracer (shaders/pathtrace.comp) on the raster modes' normals
// and BRDFs. A white furnace (a white Lambertian sphere in a uniform white environment is exactly white: the
// estimator conserves energy), the Monte Carlo error falling as 1/sqrt(N) against a high-sample reference,
// and byte-identical repeats (each pixel's random sequence depends on the pixel, the sample and the seed
// alone). Each with a twin that runs the mode through a real wrong-way variant.
#include <cmath>
#include <memory>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/procedural.h"
#include "gpu/gpu_fixture.h"

namespace wrinkle::test {
namespace {

render::Scene furnaceScene() {
    render::Scene scene;
    scene.camera.eye = {0.0f, 0.0f, 3.0f};
    scene.light.intensity = 0.0f;      // the environment alone
    scene.ambient = glm::vec3(1.0f);   // the path tracer's environment radiance
    render::SceneObject sphere;
    sphere.mesh = std::make_shared<Mesh>(makeUvSphere(128, 64));
    sphere.material.baseColor = glm::vec3(1.0f);
    sphere.material.specular = 0.0f; // Blinn-Phong without its lobe: Lambert, albedo 1
    scene.objects.push_back(sphere);
    return scene;
}

render::Scene convergenceScene() {
    render::Scene scene;
    scene.camera.eye = {0.8f, 1.0f, 3.2f};
    scene.camera.target = {0.0f, -0.3f, 0.0f};
    scene.light.position = {2.5f, 4.0f, 1.0f};
    scene.light.intensity = 2.0f;
    scene.ambient = glm::vec3(0.4f);
    render::SceneObject sphere;
    sphere.mesh = std::make_shared<Mesh>(makeUvSphere(48, 24));
    // Albedo plus specular weight below 1: the raster modes' Blinn-Phong is not energy-conserving by itself
    // (0.8 + 0.5 at the defaults), and a path tracer gains light at every bounce off such a surface.
    sphere.material.baseColor = {0.6f, 0.45f, 0.3f};
    sphere.material.specular = 0.2f;
    scene.objects.push_back(sphere);
    render::SceneObject floor;
    floor.mesh = std::make_shared<Mesh>(makePlane(2, 8.0f));
    floor.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -1.0f, 0.0f)) *
                  glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1.0f, 0.0f, 0.0f));
    floor.material.baseColor = glm::vec3(0.5f);
    floor.material.specular = 0.1f;
    scene.objects.push_back(floor);
    return scene;
}

render::DrawSettings pathtrace(int samples, const std::string& variant = "none", int seed = 0,
                               Brdf brdf = Brdf::BlinnPhong) {
    render::DrawSettings s{"pathtrace", brdf, variant};
    s.samples = samples;
    s.seed = seed;
    return s;
}

double rmse(const ImageF& a, const ImageF& b) {
    double sum = 0.0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < 3; ++c) {
                double d = double(a.at(x, y, c)) - double(b.at(x, y, c));
                sum += d * d;
            }
    return std::sqrt(sum / (3.0 * a.width * a.height));
}

// Least-squares slope of log(error) over log(samples).
double logLogSlope(const std::vector<int>& samples, const std::vector<double>& errors) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0, n = double(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
        double x = std::log(double(samples[i])), y = std::log(errors[i]);
        sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

} // namespace

class PathTracing : public GpuTest {};

TEST_F(PathTracing, WhiteFurnaceIsWhite) {
    constexpr int size = 48;
    render::Scene scene = furnaceScene();
    // Pixels well inside the silhouette (radius tan(asin(1/3)) / tan(20 deg) of the half-width: 0.97).
    auto worstInside = [&](const ImageF& image, long long& count) {
        double worst = 0.0;
        count = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                float nx = (float(x) + 0.5f) / size * 2.0f - 1.0f, ny = (float(y) + 0.5f) / size * 2.0f - 1.0f;
                if (nx * nx + ny * ny > 0.8f * 0.8f) continue;
                ++count;
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(double(image.at(x, y, c)) - 1.0));
            }
        return worst;
    };
    long long inside = 0;
    double worst = worstInside(renderLinear(scene, pathtrace(16), size, size), inside);
    std::printf("white furnace, 16 samples: worst |L - 1| = %.5f over %lld px\n", worst, inside);
    EXPECT_GT(inside, 1000);
    EXPECT_LE(worst, 0.002); // measured 0.0 (half-float target: 1 is exact)
    // The twin: the raster modes' ambient term added at every hit on top of the environment it stands for.
    double twin = worstInside(renderLinear(scene, pathtrace(16, "ambient-twice"), size, size), inside);
    std::printf("  twin ambient-twice: worst |L - 1| = %.4f\n", twin);
    EXPECT_GT(twin, 0.5); // measured 1.0: every pixel is 2
}

TEST_F(PathTracing, ErrorFallsAsOneOverRootN) {
    constexpr int size = 24;
    render::Scene scene = convergenceScene();
    // The reference from another seed: its samples share nothing with the ones measured. Its own noise
    // (1/16 of the 64-sample variance) flattens the slope by about 0.02.
    ImageF reference = renderLinear(scene, pathtrace(1024, "none", 1), size, size);
    const std::vector<int> counts = {4, 16, 64};
    std::vector<double> errors, frozen;
    for (int n : counts) {
        errors.push_back(rmse(renderLinear(scene, pathtrace(n), size, size), reference));
        frozen.push_back(rmse(renderLinear(scene, pathtrace(n, "frozen-sequence"), size, size), reference));
        std::printf("pathtrace %4d samples: RMSE %.5f (frozen-sequence twin %.5f)\n", n, errors.back(), frozen.back());
    }
    double slope = logLogSlope(counts, errors), twin = logLogSlope(counts, frozen);
    std::printf("log-log slope %.3f (1/sqrt(N): -0.5); frozen-sequence twin %.3f\n", slope, twin);
    EXPECT_NEAR(slope, -0.5, 0.08); // measured -0.490 (32x32 with a 2048-sample reference, up to 256: -0.476)
    // One random sequence repeated by every sample: averaging more copies of it does not reduce its error.
    EXPECT_GT(twin, -0.1); // measured 0.00
}

TEST_F(PathTracing, HeadlessRendersAreByteIdentical) {
    render::Scene scene = convergenceScene();
    for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
        Image8 first = render(scene, pathtrace(8, "none", 0, brdf), 40, 40);
        render(scene, pathtrace(3, "none", 5, brdf), 40, 40); // something else in between
        Image8 again = render(scene, pathtrace(8, "none", 0, brdf), 40, 40);
        EXPECT_EQ(first.pixels, again.pixels) << render::brdfName(brdf);
        // The twin: another seed is another image (the comparison can fail).
        Image8 other = render(scene, pathtrace(8, "none", 1, brdf), 40, 40);
        std::size_t differing = 0;
        for (std::size_t i = 0; i < first.pixels.size(); ++i) differing += first.pixels[i] != other.pixels[i];
        EXPECT_GT(differing, first.pixels.size() / 4) << render::brdfName(brdf);
    }
}

} // namespace wrinkle::test
