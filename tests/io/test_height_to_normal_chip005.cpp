// Slide "Normal Mapping" on real data: our normals from ambientCG Chip005's Displacement map against the
// normal maps its authors baked (NormalGL, +Y up; NormalDX, green flipped). One parameter is fitted, the
// strength; the convention is not fitted — NormalDX must come out clearly worse (the must-fail twin).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/height_to_normal.h"
#include "io/image_io.h"
#include "support/normal_map_math.h"
#include "support/test_env.h"

namespace wrinkle {
namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

struct Chip005 {
    Image8 height;
    std::vector<glm::dvec3> gl, dx; // decoded reference normals
};

std::vector<glm::dvec3> decodeAll(const Image8& map) {
    std::vector<glm::dvec3> normals;
    normals.reserve(std::size_t(map.width) * std::size_t(map.height));
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) normals.push_back(test::decodeTexel(map, x, y));
    return normals;
}

const Chip005& chip005() {
    static const Chip005 data = [] {
        auto asset = [](const char* name) { return test::sharedAsset(std::string("ambientCG_Chip005_1K/") + name); };
        Chip005 d;
        d.height = io::readImage8(asset("Chip005_1K_Displacement.jpg"));
        d.gl = decodeAll(io::readImage8(asset("Chip005_1K_NormalGL.jpg")));
        d.dx = decodeAll(io::readImage8(asset("Chip005_1K_NormalDX.jpg")));
        return d;
    }();
    return data;
}

HeightToNormalOptions optionsFor(double strength, HeightFilter filter, GreenAxis green) {
    HeightToNormalOptions o;
    o.strength = float(strength);
    o.filter = filter;
    o.green = green;
    o.wrap = BorderWrap::Repeat; // ambientCG textures tile
    return o;
}

template <typename Out>
double meanErrorDegrees(double strength, HeightFilter filter, GreenAxis green, const std::vector<glm::dvec3>& reference) {
    const Chip005& d = chip005();
    Image<Out> ours = heightToNormal<Out>(d.height, optionsFor(strength, filter, green));
    double sum = 0;
    for (int y = 0; y < ours.height; ++y)
        for (int x = 0; x < ours.width; ++x)
            sum += test::angleBetween(test::decodeTexel(ours, x, y), reference[std::size_t(y) * std::size_t(ours.width) + x]);
    return sum / double(reference.size()) * kDegrees;
}

struct Fit {
    double strength;
    double meanDegrees;
};

// Golden-section search on log(strength): the mean error is unimodal in it (too flat, then too steep).
Fit fitStrength(HeightFilter filter, GreenAxis green, const std::vector<glm::dvec3>& reference) {
    auto error = [&](double logS) { return meanErrorDegrees<float>(std::exp(logS), filter, green, reference); };
    const double ratio = (std::sqrt(5.0) - 1) / 2;
    double a = std::log(0.25), b = std::log(2000.0);
    double c = b - ratio * (b - a), e = a + ratio * (b - a);
    double fc = error(c), fe = error(e);
    while (b - a > 0.01) { // 1 % in strength
        if (fc < fe) {
            b = e, e = c, fe = fc;
            c = b - ratio * (b - a), fc = error(c);
        } else {
            a = c, c = e, fc = fe;
            e = a + ratio * (b - a), fe = error(e);
        }
    }
    double best = (a + b) / 2;
    return {std::exp(best), error(best)};
}

// Mean angle after averaging both normal fields over 4x4 texel blocks: the band both maps carry. The bake
// was made from finer geometry than the 8-bit JPEG displacement holds, and JPEG's block noise sits in the
// top octaves, so per-texel angles mostly measure detail the displacement never had.
double blockErrorDegrees(double strength, GreenAxis green, const std::vector<glm::dvec3>& reference) {
    const Chip005& d = chip005();
    Image<float> ours = heightToNormal<float>(d.height, optionsFor(strength, HeightFilter::Central, green));
    constexpr int kBlock = 4;
    double sum = 0;
    int blocks = 0;
    for (int by = 0; by + kBlock <= ours.height; by += kBlock)
        for (int bx = 0; bx + kBlock <= ours.width; bx += kBlock, ++blocks) {
            glm::dvec3 a(0.0), b(0.0);
            for (int y = by; y < by + kBlock; ++y)
                for (int x = bx; x < bx + kBlock; ++x) {
                    a += test::decodeTexel(ours, x, y);
                    b += reference[std::size_t(y) * std::size_t(ours.width) + std::size_t(x)];
                }
            sum += test::angleBetween(glm::normalize(a), glm::normalize(b));
        }
    return sum / blocks * kDegrees;
}

TEST(HeightToNormalChip005, MatchesItsNormalGLAndClearlyNotItsNormalDX) {
    ASSERT_EQ(chip005().height.width, 1024);
    const Fit gl = fitStrength(HeightFilter::Central, GreenAxis::YUp, chip005().gl);
    const Fit dxBest = fitStrength(HeightFilter::Central, GreenAxis::YUp, chip005().dx); // its own best strength
    const double dx = meanErrorDegrees<float>(gl.strength, HeightFilter::Central, GreenAxis::YUp, chip005().dx);
    const double gl8 = meanErrorDegrees<std::uint8_t>(gl.strength, HeightFilter::Central, GreenAxis::YUp, chip005().gl);
    const double flat = meanErrorDegrees<float>(1e-6, HeightFilter::Central, GreenAxis::YUp, chip005().gl);
    const double glBlock = blockErrorDegrees(gl.strength, GreenAxis::YUp, chip005().gl);
    const double dxBlock = blockErrorDegrees(gl.strength, GreenAxis::YUp, chip005().dx);
    const double flatBlock = blockErrorDegrees(1e-6, GreenAxis::YUp, chip005().gl);
    std::printf("Chip005 central: NormalGL fit strength %.2f texels, mean error %.3f deg (8-bit output %.3f deg), "
                "a flat map %.3f deg, NormalDX at that strength %.3f deg, its own best (strength %.2f) %.3f deg; "
                "over 4x4 blocks: GL %.3f, flat %.3f, DX %.3f deg\n",
                gl.strength, gl.meanDegrees, gl8, flat, dx, dxBest.strength, dxBest.meanDegrees, glBlock, flatBlock,
                dxBlock);
    RecordProperty("fitted_strength", std::to_string(gl.strength));
    RecordProperty("mean_error_gl_deg", std::to_string(gl.meanDegrees));
    RecordProperty("mean_error_dx_deg", std::to_string(dx));
    // Measured (GCC 12, Release): strength 2.35 texels, mean 3.272 deg (8-bit output 3.266), flat 4.026,
    // DX at that strength 4.538, DX's own best 4.006 at strength 0.25 (the search's floor); 4x4 blocks:
    // GL 1.277, flat 2.084, DX 2.409 deg.
    EXPECT_GT(gl.strength, 2.0);
    EXPECT_LT(gl.strength, 2.8);
    EXPECT_LT(gl.meanDegrees, 3.4);
    EXPECT_LT(gl8, gl.meanDegrees + 0.05); // 8-bit output costs almost nothing on top
    EXPECT_LT(gl.meanDegrees, 0.85 * flat) << "the fitted map must explain the bake better than no map at all";
    EXPECT_LT(glBlock, 0.65 * flatBlock) << "in the band both maps carry, most of the bake is explained";
    // Must-fail twins: the DirectX map is the wrong convention. At the fitted strength it is worse than a
    // flat map (measured 1.127x); left free, its best strength is (almost) no bump at all: the search's floor.
    EXPECT_GT(dx, 1.08 * flat);
    EXPECT_GT(dxBlock, 1.8 * glBlock); // measured 1.89x
    EXPECT_GT(dxBest.meanDegrees, 0.97 * flat); // measured 0.995x
    EXPECT_LT(dxBest.strength, 0.3);
}

TEST(HeightToNormalChip005, YDownOutputMatchesNormalDXAsWellAsYUpMatchesNormalGL) {
    const double strength = fitStrength(HeightFilter::Central, GreenAxis::YUp, chip005().gl).strength;
    const double up = meanErrorDegrees<float>(strength, HeightFilter::Central, GreenAxis::YUp, chip005().gl);
    const double down = meanErrorDegrees<float>(strength, HeightFilter::Central, GreenAxis::YDown, chip005().dx);
    const double crossed = meanErrorDegrees<float>(strength, HeightFilter::Central, GreenAxis::YDown, chip005().gl);
    EXPECT_NEAR(down, up, 0.05);   // measured 3.234 against 3.272 deg (0.038 apart)
    EXPECT_GT(crossed, 1.3 * up); // twin (measured 1.40x)
}

TEST(HeightToNormalChip005, EveryFilterFitsAtTheSameStrengthScale) {
    // Normalised filters: the fitted strength means the same slope whatever the filter, so the fits agree
    // closely (they differ only by how much each filter smooths the JPEG noise and fine detail).
    std::vector<Fit> fits;
    for (HeightFilter filter : {HeightFilter::Central, HeightFilter::Sobel, HeightFilter::Scharr}) {
        fits.push_back(fitStrength(filter, GreenAxis::YUp, chip005().gl));
        std::printf("Chip005 %s: strength %.2f, mean error %.3f deg\n", toString(filter).c_str(), fits.back().strength,
                    fits.back().meanDegrees);
    }
    // Measured: central 2.35, sobel 2.47, scharr 2.45 texels (within 5 %); means 3.255 to 3.272 deg.
    for (const Fit& fit : fits) {
        EXPECT_NEAR(fit.strength / fits[0].strength, 1.0, 0.1);
        EXPECT_LT(fit.meanDegrees, 3.4);
    }
}

} // namespace
} // namespace wrinkle
