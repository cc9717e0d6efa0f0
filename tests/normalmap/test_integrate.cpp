// normal2height's maths (normalmap/integrate.h): heights → height2normal → slopes → heights, against bounds
// derived from 8-bit rounding through the solver's own noise gain; the gain itself against a Monte Carlo;
// ambientCG Chip005 for real data.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <type_traits>

#include "core/height_to_normal.h"
#include "io/image_io.h"
#include "normalmap/integrate.h"
#include "normalmap/normal_field.h"
#include "support/normal_map_math.h"
#include "support/test_env.h"

namespace wrinkle::normalmap {
namespace {

constexpr double kPi = std::numbers::pi;

using test::fieldOf;

// Sines of whole periods (they tile) with a mixed term, amplitudes in texels.
ImageF sines(int n) {
    return fieldOf(n, n, [n](double x, double y) {
        const double u = 2 * kPi * x / n, v = 2 * kPi * y / n;
        return 6.0 * std::sin(3 * u) * std::cos(2 * v) + 4.0 * std::sin(u + 5 * v);
    });
}
// Gaussian bumps, σ 6-10 texels, 12 texels tall; flat at the edges, so they tile too.
ImageF bumps(int n) {
    return fieldOf(n, n, [n](double x, double y) {
        double h = 0.0;
        const double centres[4][3] = {{0.3, 0.3, 6}, {0.7, 0.35, 8}, {0.4, 0.72, 10}, {0.75, 0.75, 7}};
        for (const auto& c : centres) {
            const double dx = x - c[0] * n, dy = y - c[1] * n;
            h += 12.0 * std::exp(-(dx * dx + dy * dy) / (2 * c[2] * c[2]));
        }
        return h;
    });
}

HeightToNormalOptions bake(BorderWrap wrap, HeightFilter filter = HeightFilter::Central) {
    HeightToNormalOptions o;
    o.strength = 1.0f; // float heights in texels
    o.wrap = wrap;
    o.filter = filter;
    return o;
}

double mean(const ImageF& image) {
    double sum = 0.0;
    for (float v : image.pixels) sum += v;
    return sum / double(image.pixels.size());
}

// RMS of (recovered − truth) after removing each one's mean: the free constant.
double rmsError(const ImageF& recovered, const ImageF& truth) {
    const double mr = mean(recovered), mt = mean(truth);
    double sum = 0.0;
    for (std::size_t i = 0; i < truth.pixels.size(); ++i) {
        const double d = (recovered.pixels[i] - mr) - (truth.pixels[i] - mt);
        sum += d * d;
    }
    return std::sqrt(sum / double(truth.pixels.size()));
}

// The RMS slope error 8-bit rounding makes, from the uniform-rounding model (not from the encoder): each
// component off by a uniform error of ±1/255 (variance (1/255)²/3); p = −nx/nz moves by
// −(δnx·nz − nx·δnz)/nz², variance (1/255)²/3 · (nz² + nx²)/nz⁴; likewise q. Averaged over the exact normals.
double predictedSlopeSigma(const ImageF& heights, BorderWrap wrap) {
    const ImageF exact = heightToNormal<float>(heights, bake(wrap));
    const double unit = 1.0 / (255.0 * 255.0 * 3.0);
    double sum = 0.0;
    for (std::size_t i = 0; i < exact.pixels.size(); i += 3) {
        const double nx = exact.pixels[i], ny = exact.pixels[i + 1], nz = exact.pixels[i + 2];
        sum += unit * ((nz * nz + nx * nx) + (nz * nz + ny * ny)) / (2 * nz * nz * nz * nz);
    }
    return std::sqrt(sum / double(exact.pixels.size() / 3));
}

template <typename Out>
ImageF roundTrip(const ImageF& heights, BorderWrap wrap, SlopeModel model = SlopeModel::Central,
                 HeightFilter filter = HeightFilter::Central, ZeroCode zero = ZeroCode::AsZero) {
    const Image<Out> map = heightToNormal<Out>(heights, bake(wrap, filter));
    IntegrateOptions o;
    o.wrap = wrap;
    o.model = model;
    if constexpr (std::is_same_v<Out, float>) return integrateSlopes(slopesOf(decodeNormals(map), GreenAxis::YUp), o);
    else return integrateSlopes(slopesOf(decodeNormals(map, Transfer::Linear, zero), GreenAxis::YUp), o);
}

TEST(Integrate, FloatMapsComeBackExactlyUnderEachFilterAndWrap) {
    // Float FFTs of heights ten texels tall: central and scharr measured 0.6-1.0e-6; sobel 1.5-2.1e-5, its
    // symbol vanishing along the whole Nyquist lines, where float rounding is amplified.
    constexpr double kFloatBound = 2e-6, kSobelBound = 3e-5;
    const ImageF h = sines(96);
    for (BorderWrap wrap : {BorderWrap::Repeat, BorderWrap::Clamp})
        for (auto [filter, model] : {std::pair{HeightFilter::Central, SlopeModel::Central},
                                     std::pair{HeightFilter::Sobel, SlopeModel::Sobel},
                                     std::pair{HeightFilter::Scharr, SlopeModel::Scharr}}) {
            const double error = rmsError(roundTrip<float>(h, wrap, model, filter), h);
            std::printf("float round trip %s %s: RMS %.2e texels\n", toString(wrap).c_str(), toString(model).c_str(), error);
            EXPECT_LT(error, model == SlopeModel::Sobel ? kSobelBound : kFloatBound) << toString(wrap) << " " << toString(model);
        }
    // Must-fail twins: the wrong operator, the wrong wrap (the borders of a clamped map read as tiling).
    const ImageF bump = bumps(96);
    const double exactModel = rmsError(roundTrip<float>(h, BorderWrap::Repeat, SlopeModel::Exact), h);
    const ImageF ramp = fieldOf(64, 48, [](double x, double y) { return 0.3 * x - 0.1 * y; });
    const ImageF clamped = heightToNormal<float>(ramp, bake(BorderWrap::Clamp));
    IntegrateOptions asTiling;
    const double tiling = rmsError(integrateSlopes(slopesOf(decodeNormals(clamped), GreenAxis::YUp), asTiling), ramp);
    std::printf("twins: sines read as exact derivatives %.3f texels; a clamped ramp read as tiling %.3f texels\n",
                exactModel, tiling);
    EXPECT_GT(exactModel, 0.04); // measured 0.051: sin ω is not ω
    EXPECT_GT(tiling, 4.0);      // measured 5.6: the ramp's wrap seam
    EXPECT_LT(rmsError(roundTrip<float>(ramp, BorderWrap::Clamp), ramp), kFloatBound);
    EXPECT_LT(rmsError(roundTrip<float>(bump, BorderWrap::Clamp), bump), kFloatBound);
}

TEST(Integrate, NoiseGainMatchesAMonteCarloOfWhiteSlopeNoise) {
    // The independent oracle for the bound below: integrate pure noise and measure.
    std::mt19937 rng(7);
    std::normal_distribution<float> noise(0.0f, 0.01f);
    for (BorderWrap wrap : {BorderWrap::Repeat, BorderWrap::Clamp}) {
        SlopeField s;
        s.width = 128;
        s.height = 96;
        s.p.resize(128 * 96);
        s.q.resize(128 * 96);
        for (float& v : s.p) v = noise(rng);
        for (float& v : s.q) v = noise(rng);
        IntegrateOptions o;
        o.wrap = wrap;
        const ImageF h = integrateSlopes(s, o);
        const double rms = std::sqrt([&] {
            double m = mean(h), sum = 0.0;
            for (float v : h.pixels) sum += (v - m) * (v - m);
            return sum / double(h.pixels.size());
        }());
        const double predicted = 0.01 * heightNoiseGain(128, 96, o);
        std::printf("white slope noise 0.01, %s: RMS height %.5f, predicted %.5f\n", toString(wrap).c_str(), rms,
                    predicted);
        EXPECT_NEAR(rms / predicted, 1.0, 0.1) << toString(wrap);
    }
}

// The white model above assumes rounding errors independent from texel to texel. Where slopes vary by a
// code or more every few texels (the sines) that holds, measured 1.02x. Where they dwell inside one code
// (the bumps' long flat tails; code 128 read as 0 leaves small positive slopes half a step low, which costs
// the clamped sines their own 1.44x) the error is systematic and low in frequency, which integration
// amplifies: measured 5.3x for the bumps. Each bound is its measured multiple of the model plus 20 %.
TEST(Integrate, EightBitRoundTripsStayWithinTheRoundingBound) {
    struct Case {
        const char* name;
        ImageF heights;
        BorderWrap wrap;
        double measuredMultiple;
    };
    const Case cases[] = {{"sines", sines(256), BorderWrap::Repeat, 1.02},
                          {"bumps", bumps(256), BorderWrap::Repeat, 5.35},
                          {"sines clamped", sines(256), BorderWrap::Clamp, 1.44}};
    for (const Case& c : cases) {
        IntegrateOptions o;
        o.wrap = c.wrap;
        const double predicted = predictedSlopeSigma(c.heights, c.wrap) * heightNoiseGain(256, 256, o);
        const double error = rmsError(roundTrip<std::uint8_t>(c.heights, c.wrap), c.heights);
        std::printf("8-bit round trip %s: RMS height error %.4f texels, white rounding model %.4f (%.2fx)\n", c.name,
                    error, predicted, error / predicted);
        EXPECT_LT(error, 1.2 * c.measuredMultiple * predicted) << c.name;
        EXPECT_GT(error, 0.5 * predicted) << c.name << ": the 8-bit round trip cannot beat rounding";
    }
    // Twin: the same 8-bit map integrated as if it were made by Sobel (the wrong operator) misses by far more.
    const ImageF h = sines(256);
    IntegrateOptions o;
    const double predicted = predictedSlopeSigma(h, BorderWrap::Repeat) * heightNoiseGain(256, 256, o);
    EXPECT_GT(rmsError(roundTrip<std::uint8_t>(h, BorderWrap::Repeat, SlopeModel::Sobel), h), 10 * predicted);
}

TEST(Integrate, AClampedRampComesBackUpToTheTiltItsOneCodeCarries) {
    // Every texel of a ramp has one normal, so rounding is one bias for the whole map, not noise: the
    // recovered ramp is off by the plane δp·x + δq·r, δ the decoded slope minus the true one. Worked by hand
    // for slope (0.25, 0): n = (−0.2425, 0, 0.9701) encodes to (97, 128, 251), which decodes to
    // (−0.2392, 0.0039, 0.9686): δp = 0.24696 − 0.25; δq = 0.00405 as the shaders decode code 128, 0 as
    // normal2height reads it (ZeroCode::AsZero).
    const int w = 200, h = 120;
    const ImageF ramp = fieldOf(w, h, [](double x, double) { return 0.25 * x; });
    const double dp = 0.2392157 / 0.9686275 - 0.25, dq = 0.0039216 / 0.9686275;
    const double tiltX = dp * dp * (w * w - 1) / 12.0, tiltY = dq * dq * (h * h - 1) / 12.0;
    const double asZero = rmsError(roundTrip<std::uint8_t>(ramp, BorderWrap::Clamp), ramp);
    const double asShaders = rmsError(roundTrip<std::uint8_t>(ramp, BorderWrap::Clamp, SlopeModel::Central,
                                                              HeightFilter::Central, ZeroCode::AsShaders), ramp);
    std::printf("8-bit clamped ramp: RMS error %.4f texels (plane %.4f); code 128 decoded as the shaders do %.4f "
                "(plane %.4f)\n", asZero, std::sqrt(tiltX), asShaders, std::sqrt(tiltX + tiltY));
    // measured within 0.1 % of each plane; the border texels (slope 0.125 under clamp) have codes of their own
    EXPECT_NEAR(asZero, std::sqrt(tiltX), 0.03 * std::sqrt(tiltX));
    EXPECT_NEAR(asShaders, std::sqrt(tiltX + tiltY), 0.03 * std::sqrt(tiltX + tiltY)) << "twin: 1.28x the error";
}

double correlation(const ImageF& a, const ImageF& b) {
    const double ma = mean(a), mb = mean(b);
    double ab = 0.0, aa = 0.0, bb = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const double x = a.pixels[i] - ma, y = b.pixels[i] - mb;
        ab += x * y, aa += x * x, bb += y * y;
    }
    return ab / std::sqrt(aa * bb);
}

ImageF chipDisplacementTexels(float strength) {
    const Image8 d = io::readImage8(test::sharedAsset("ambientCG_Chip005_1K/Chip005_1K_Displacement.jpg"));
    ImageF h(d.width, d.height, 1);
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x) h.at(x, y) = strength * float(d.at(x, y, 0)) / 255.0f;
    return h;
}

TEST(IntegrateChip005, ItsDisplacementRoundTripsWithinTheRoundingBound) {
    const ImageF h = chipDisplacementTexels(3.0f); // the strength its NormalGL fits best (HeightToNormalChip005)
    IntegrateOptions o;
    const double predicted = predictedSlopeSigma(h, BorderWrap::Repeat) * heightNoiseGain(h.width, h.height, o);
    const double error = rmsError(roundTrip<std::uint8_t>(h, BorderWrap::Repeat), h);
    std::printf("Chip005 displacement, 8-bit round trip: RMS error %.4f texels (rounding model %.4f; span 3)\n", error,
                predicted);
    // Measured 1.84x the white model: the JPEG's 8-bit heights make slopes of a few discrete values, and each
    // value rounds the same way wherever it occurs (see EightBitRoundTripsStayWithinTheRoundingBound).
    EXPECT_LT(error, 1.2 * 1.84 * predicted);
    EXPECT_GT(error, 0.5 * predicted);
}

TEST(IntegrateChip005, HeightsFromItsNormalGLFollowItsDisplacementAndFromNormalDXDoNot) {
    auto fromMap = [](const char* name, SlopeModel model) {
        const Image8 map = io::readImage8(test::sharedAsset(std::string("ambientCG_Chip005_1K/") + name));
        IntegrateOptions o;
        o.model = model;
        return integrateSlopes(slopesOf(decodeNormals(map), GreenAxis::YUp), o);
    };
    const ImageF truth = chipDisplacementTexels(1.0f);
    const double central = correlation(fromMap("Chip005_1K_NormalGL.jpg", SlopeModel::Central), truth);
    const double exact = correlation(fromMap("Chip005_1K_NormalGL.jpg", SlopeModel::Exact), truth);
    const double dx = correlation(fromMap("Chip005_1K_NormalDX.jpg", SlopeModel::Central), truth);
    std::printf("Chip005 heights vs Displacement: NormalGL central %.3f, exact %.3f; NormalDX read as GL %.3f\n",
                central, exact, dx);
    EXPECT_GT(central, 0.60); // measured 0.630
    EXPECT_GT(exact, 0.67);   // measured 0.699: the bake's slopes are true derivatives
    EXPECT_LT(std::abs(dx), 0.1) << "twin: the wrong convention integrates to unrelated heights (measured 0.03)";
}

} // namespace
} // namespace wrinkle::normalmap
