// Slide "Normal Mapping": the height → normal converter against analytic height fields.
// Each comparison has a twin that must fail (the test could tell a wrong converter from a right one).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "core/error.h"
#include "core/height_to_normal.h"
#include "support/normal_map_math.h"

namespace wrinkle {
namespace {

using test::angleBetween;
using test::decodeTexel;

constexpr double kPi = 3.14159265358979323846;
const double kWorst8 = worstQuantisationAngle(8);

HeightToNormalOptions withOptions(float strength, HeightFilter filter = HeightFilter::Central,
                                  BorderWrap wrap = BorderWrap::Repeat, GreenAxis green = GreenAxis::YUp) {
    HeightToNormalOptions o;
    o.strength = strength;
    o.filter = filter;
    o.wrap = wrap;
    o.green = green;
    return o;
}

using test::fieldOf;

Image8 randomHeights(int w, int h, unsigned seed) {
    std::mt19937 rng(seed);
    Image8 image(w, h, 1);
    for (auto& v : image.pixels) v = std::uint8_t(rng() & 0xff);
    return image;
}

template <typename T>
Image<T> flipVertically(const Image<T>& in) {
    Image<T> out(in.width, in.height, in.channels);
    for (int y = 0; y < in.height; ++y)
        for (int x = 0; x < in.width; ++x)
            for (int c = 0; c < in.channels; ++c) out.at(x, in.height - 1 - y, c) = in.at(x, y, c);
    return out;
}

const HeightFilter kFilters[] = {HeightFilter::Central, HeightFilter::Sobel, HeightFilter::Scharr};

// ---- analytic height fields ------------------------------------------------------------------------------

TEST(HeightToNormal, FlatFieldGivesStraightUpExactly) {
    Image8 flat8(9, 7, 1, 77);
    for (HeightFilter filter : kFilters)
        for (BorderWrap wrap : {BorderWrap::Repeat, BorderWrap::Clamp}) {
            auto options = withOptions(100.0f, filter, wrap);
            auto n8 = heightToNormal<std::uint8_t>(flat8, options);
            auto n16 = heightToNormal<std::uint16_t>(flat8, options);
            auto nf = heightToNormal<float>(ImageF(5, 3, 1, 0.25f), options);
            for (std::size_t i = 0; i < n8.pixels.size(); i += 3) {
                ASSERT_EQ(n8.pixels[i], 128);
                ASSERT_EQ(n8.pixels[i + 1], 128);
                ASSERT_EQ(n8.pixels[i + 2], 255);
                ASSERT_EQ(n16.pixels[i], 32768);
                ASSERT_EQ(n16.pixels[i + 2], 65535);
            }
            for (std::size_t i = 0; i < nf.pixels.size(); i += 3) {
                ASSERT_EQ(nf.pixels[i], 0.0f);
                ASSERT_EQ(nf.pixels[i + 1], 0.0f);
                ASSERT_EQ(nf.pixels[i + 2], 1.0f);
            }
        }
}

TEST(HeightToNormal, RampOfOneCodePerTexelAtStrength255IsFortyFiveDegreesForEveryFilter) {
    // The strength unit: white stands `strength` texels above black. One 8-bit step per texel at strength
    // 255 is a slope of 1: the normal (−1, 0, 1)/√2 → codes (37, 128, 218).
    Image8 alongX(256, 8, 1), alongRows(8, 256, 1);
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 8; ++x) {
            alongX.at(y, x) = std::uint8_t(y);
            alongRows.at(x, y) = std::uint8_t(y); // grows toward the image bottom, i.e. falls toward +Y
        }
    for (HeightFilter filter : kFilters) {
        auto nx = heightToNormal<std::uint8_t>(alongX, withOptions(255.0f, filter, BorderWrap::Clamp));
        auto ny = heightToNormal<std::uint8_t>(alongRows, withOptions(255.0f, filter, BorderWrap::Clamp));
        auto nyDown = heightToNormal<std::uint8_t>(alongRows, withOptions(255.0f, filter, BorderWrap::Clamp, GreenAxis::YDown));
        for (int i = 1; i < 255; ++i)
            for (int j = 1; j < 7; ++j) {
                ASSERT_EQ(nx.at(i, j, 0), 37) << toString(filter);
                ASSERT_EQ(nx.at(i, j, 1), 128);
                ASSERT_EQ(nx.at(i, j, 2), 218);
                ASSERT_EQ(ny.at(j, i, 0), 128);
                ASSERT_EQ(ny.at(j, i, 1), 218) << "a surface falling toward the image bottom faces +Y (green up)";
                ASSERT_EQ(nyDown.at(j, i, 1), 37) << "must-fail twin: DirectX green is the mirror";
            }
    }
}

TEST(HeightToNormal, LinearRampIsTheExactConstantNormalForEveryInputType) {
    const double a = 0.003, b = -0.002, strength = 150.0; // slopes per texel in height units
    glm::dvec3 expected = glm::normalize(glm::dvec3(-strength * a, strength * b, 1.0)); // rows grow downward
    ImageF ramp = fieldOf(64, 48, [&](double x, double y) { return 0.4 + a * x + b * y; });
    Image16 ramp16(64, 48, 1);
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) ramp16.at(x, y) = std::uint16_t(20000 + 100 * x - 50 * y);
    glm::dvec3 expected16 = glm::normalize(glm::dvec3(-strength * 100 / 65535.0, strength * -50 / 65535.0, 1.0));
    for (HeightFilter filter : kFilters) {
        auto nf = heightToNormal<float>(ramp, withOptions(float(strength), filter, BorderWrap::Clamp));
        auto n16 = heightToNormal<float>(ramp16, withOptions(float(strength), filter, BorderWrap::Clamp));
        for (int y = 1; y < 47; ++y)
            for (int x = 1; x < 63; ++x) {
                ASSERT_LT(angleBetween(expected, decodeTexel(nf, x, y)), 1e-5) << toString(filter);
                ASSERT_LT(angleBetween(expected16, decodeTexel(n16, x, y)), 1e-6) << toString(filter);
            }
        // must-fail twin: the real converter with DirectX green (the other sign of dy) misses it clearly
        auto down = heightToNormal<float>(ramp, withOptions(float(strength), filter, BorderWrap::Clamp, GreenAxis::YDown));
        EXPECT_GT(angleBetween(expected, decodeTexel(down, 10, 10)), 0.3); // measured 0.534 rad
    }
}

// The exact discrete derivative of h = A·sin(wx·x)·cos(wy·y) under a filter: central differences give
// sin(w)·cos(w·x), and the cross-axis smoothing (side, centre, side) multiplies by (2·side·cos w + centre) /
// (2·side + centre). +y is the image top, so ∂/∂y_up = −∂/∂row.
glm::dvec2 sinusoidGradient(double A, double wx, double wy, double x, double y, HeightFilter filter) {
    double side = filter == HeightFilter::Central ? 0 : filter == HeightFilter::Sobel ? 1 : 3;
    double centre = filter == HeightFilter::Central ? 1 : filter == HeightFilter::Sobel ? 2 : 10;
    auto smooth = [&](double w) { return (2 * side * std::cos(w) + centre) / (2 * side + centre); };
    double gx = A * std::sin(wx) * std::cos(wx * x) * std::cos(wy * y) * smooth(wy);
    double gyUp = A * std::sin(wx * x) * std::sin(wy * y) * std::sin(wy) * smooth(wx);
    return {gx, gyUp};
}

TEST(HeightToNormal, SinusoidMatchesItsClosedFormWithinTheQuantisationBound) {
    const int size = 128;
    const double A = 0.5, wx = 2 * kPi / 32, wy = 2 * kPi / 16, strength = 8.0; // slopes up to ~45°
    ImageF field = fieldOf(size, size, [&](double x, double y) { return A * std::sin(wx * x) * std::cos(wy * y); });
    for (HeightFilter filter : kFilters) {
        auto n8 = heightToNormal<std::uint8_t>(field, withOptions(float(strength), filter));
        auto nf = heightToNormal<float>(field, withOptions(float(strength), filter));
        // The twin: the real converter with the neighbouring filter (central for the smoothing ones, Sobel
        // for central) against this filter's closed form.
        HeightFilter neighbour = filter == HeightFilter::Central ? HeightFilter::Sobel : HeightFilter::Central;
        auto other8 = heightToNormal<std::uint8_t>(field, withOptions(float(strength), neighbour));
        double worst8 = 0, worstFloat = 0, worstNeighbour = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                glm::dvec2 g = strength * sinusoidGradient(A, wx, wy, x, y, filter);
                glm::dvec3 expected = glm::normalize(glm::dvec3(-g.x, -g.y, 1.0));
                worst8 = std::max(worst8, angleBetween(expected, decodeTexel(n8, x, y)));
                worstFloat = std::max(worstFloat, angleBetween(expected, decodeTexel(nf, x, y)));
                worstNeighbour = std::max(worstNeighbour, angleBetween(expected, decodeTexel(other8, x, y)));
            }
        EXPECT_LE(worstFloat, 5e-7) << toString(filter); // measured 0.9e-7 to 1.2e-7 rad
        EXPECT_LE(worst8, kWorst8 + 2e-6) << toString(filter); // the derived bound; measured 0.82 to 0.90 of it
        EXPECT_GT(worst8, 0.5 * kWorst8) << "8-bit output is quantised, so some texel shows it";
        // must-fail twin: the neighbouring filter's map misses this filter's closed form (measured 2.4 to 3.0
        // times the 8-bit bound)
        EXPECT_GT(worstNeighbour, 2 * kWorst8) << toString(filter) << " " << worstNeighbour;
    }
}

TEST(HeightToNormal, HemisphereMatchesItsClosedFormAndTheSphereNormal) {
    const int size = 160;
    const double R = 60.0, cx = 80.0, cy = 80.0, strength = 50.0;
    // Heights in units such that strength × height = height in texels: a true hemisphere of radius R texels.
    auto h = [&](double x, double y) {
        double r2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
        return r2 < R * R ? std::sqrt(R * R - r2) / strength : 0.0;
    };
    ImageF field = fieldOf(size, size, h);
    auto n8 = heightToNormal<std::uint8_t>(field, withOptions(float(strength)));
    auto nf = heightToNormal<float>(field, withOptions(float(strength)));
    auto nDown = heightToNormal<float>(field, withOptions(float(strength), HeightFilter::Central, BorderWrap::Repeat,
                                                          GreenAxis::YDown));
    double worst8 = 0, worstSphere = 0, worstDown = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            double r = std::hypot(x - cx, y - cy);
            if (r > 0.6 * R) continue;
            // The central difference evaluated in closed form, in double.
            glm::dvec2 g(strength * (h(x + 1, y) - h(x - 1, y)) / 2, strength * (h(x, y - 1) - h(x, y + 1)) / 2);
            glm::dvec3 discrete = glm::normalize(glm::dvec3(-g, 1.0));
            glm::dvec3 sphere = glm::normalize(glm::dvec3(x - cx, cy - y, std::sqrt(R * R - r * r)));
            worst8 = std::max(worst8, angleBetween(discrete, decodeTexel(n8, x, y)));
            worstSphere = std::max(worstSphere, angleBetween(sphere, decodeTexel(nf, x, y)));
            worstDown = std::max(worstDown, angleBetween(sphere, decodeTexel(nDown, x, y)));
        }
    EXPECT_LE(worst8, kWorst8 + 2e-6);
    // central differences' truncation error on a radius-60 sphere: measured 0.0093 deg
    EXPECT_LE(worstSphere, 0.02 * kPi / 180);
    EXPECT_GT(worstDown, 60 * kPi / 180) << "must-fail twin: DirectX green tilts the upper half the wrong way"; // 73.8
}

// ---- borders, mirrors, equivalences ----------------------------------------------------------------------

TEST(HeightToNormal, RepeatWrapsToTheOppositeEdgeAndClampHoldsTheEdge) {
    Image8 ramp(16, 4, 1);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 16; ++x) ramp.at(x, y) = std::uint8_t(4 * x); // 0 … 60
    const float strength = 255.0f / 4.0f;                              // slope 1 in the interior
    auto repeat = heightToNormal<float>(ramp, withOptions(strength, HeightFilter::Central, BorderWrap::Repeat));
    auto clamp = heightToNormal<float>(ramp, withOptions(strength, HeightFilter::Central, BorderWrap::Clamp));
    auto expectedX = [&](double dxCodes) { return glm::normalize(glm::dvec3(-dxCodes / 2 * strength / 255.0, 0, 1)); };
    for (int y = 0; y < 4; ++y) {
        EXPECT_LT(angleBetween(expectedX(8), decodeTexel(repeat, 7, y)), 1e-6); // interior: the same for both
        EXPECT_LT(angleBetween(expectedX(8), decodeTexel(clamp, 7, y)), 1e-6);
        EXPECT_LT(angleBetween(expectedX(4 - 60), decodeTexel(repeat, 0, y)), 1e-6); // h[1] − h[15]
        EXPECT_LT(angleBetween(expectedX(0 - 56), decodeTexel(repeat, 15, y)), 1e-6); // h[0] − h[14]
        EXPECT_LT(angleBetween(expectedX(4 - 0), decodeTexel(clamp, 0, y)), 1e-6);    // h[1] − h[0]
        EXPECT_LT(angleBetween(expectedX(60 - 56), decodeTexel(clamp, 15, y)), 1e-6); // h[15] − h[14]
        EXPECT_GT(angleBetween(decodeTexel(repeat, 0, y), decodeTexel(clamp, 0, y)), 0.5); // twin
    }
    // A field periodic in the image: repeat makes the border columns exactly like the interior ones.
    ImageF periodic = fieldOf(32, 32, [](double x, double y) { return std::sin(2 * kPi * x / 8) * std::cos(2 * kPi * y / 16); });
    auto rp = heightToNormal<std::uint8_t>(periodic, withOptions(4.0f, HeightFilter::Sobel, BorderWrap::Repeat));
    auto cl = heightToNormal<std::uint8_t>(periodic, withOptions(4.0f, HeightFilter::Sobel, BorderWrap::Clamp));
    int clampDiffers = 0;
    for (int y = 0; y < 32; ++y)
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(rp.at(0, y, c), rp.at(8, y, c));
            EXPECT_EQ(rp.at(31, y, c), rp.at(23, y, c));
            EXPECT_EQ(rp.at(y, 0, c), rp.at(y, 16, c));
            clampDiffers += cl.at(0, y, c) != cl.at(8, y, c);
        }
    EXPECT_GT(clampDiffers, 70); // measured 89 of the 96 border values
}

TEST(HeightToNormal, YDownOfTheFlippedMapIsTheFlippedYUpMapBitForBit) {
    Image8 height = randomHeights(37, 29, 7);
    for (HeightFilter filter : kFilters)
        for (BorderWrap wrap : {BorderWrap::Repeat, BorderWrap::Clamp}) {
            auto up = heightToNormal<std::uint8_t>(height, withOptions(3.0f, filter, wrap, GreenAxis::YUp));
            auto downOfFlipped = heightToNormal<std::uint8_t>(flipVertically(height), withOptions(3.0f, filter, wrap, GreenAxis::YDown));
            EXPECT_EQ(flipVertically(up).pixels, downOfFlipped.pixels) << toString(filter);
            auto down = heightToNormal<std::uint8_t>(height, withOptions(3.0f, filter, wrap, GreenAxis::YDown));
            EXPECT_NE(up.pixels, down.pixels); // must-fail twin: the two conventions are not the same map
            auto upF = heightToNormal<float>(height, withOptions(3.0f, filter, wrap, GreenAxis::YUp));
            auto downF = heightToNormal<float>(height, withOptions(3.0f, filter, wrap, GreenAxis::YDown));
            for (std::size_t i = 0; i < upF.pixels.size(); i += 3) {
                ASSERT_EQ(upF.pixels[i], downF.pixels[i]);
                ASSERT_EQ(upF.pixels[i + 1], -downF.pixels[i + 1]);
                ASSERT_EQ(upF.pixels[i + 2], downF.pixels[i + 2]);
            }
        }
}

TEST(HeightToNormal, FastPathsAgreeBitForBitWithScalarAndAcrossThreadCounts) {
    Image8 height = randomHeights(1037, 67, 11); // odd sizes: SIMD tails and chunk tails
    for (HeightFilter filter : kFilters) {
        auto options = withOptions(5.0f, filter);
        options.threads = 1;
        options.simd = false;
        auto scalar8 = heightToNormal<std::uint8_t>(height, options);
        auto scalar16 = heightToNormal<std::uint16_t>(height, options);
        auto scalarF = heightToNormal<float>(height, options);
        ASSERT_EQ(scalar8.pixels.size(), 1037u * 67u * 3u); // not two empty images
        for (int threads : {1, 2, 7}) {
            options.threads = threads;
            options.simd = true;
            EXPECT_EQ(heightToNormal<std::uint8_t>(height, options).pixels, scalar8.pixels) << threads;
            EXPECT_EQ(heightToNormal<std::uint16_t>(height, options).pixels, scalar16.pixels) << threads;
            EXPECT_EQ(heightToNormal<float>(height, options).pixels, scalarF.pixels) << threads;
        }
        // The fast kernel against the plain reference gradient.
        ImageF asFloat(height.width, height.height, 1);
        for (std::size_t i = 0; i < height.pixels.size(); ++i) asFloat.pixels[i] = height.pixels[i] / 255.0f;
        for (int y : {0, 33, 66})
            for (int x : {0, 1, 500, 1036}) {
                glm::dvec2 g = 5.0 * referenceGradient(asFloat, x, y, filter, BorderWrap::Repeat);
                ASSERT_LT(angleBetween(glm::normalize(glm::dvec3(-g, 1.0)), decodeTexel(scalarF, x, y)), 1e-6);
            }
    }
}

// The 8-bit central path may look every texel up in a table of all 511² gradients; it must give the
// kernel's own bits under every option that changes the table, including the random map's extreme
// gradients (±255) and a strength large enough to saturate codes.
TEST(HeightToNormal, GradientTableGivesTheKernelsBitsUnderEveryOption) {
    Image8 height = randomHeights(523, 41, 5);
    height.at(7, 3) = 255, height.at(9, 3) = 0, height.at(8, 2) = 0, height.at(8, 4) = 255; // dx = -255, dy = -255
    std::size_t saturated = 0;
    for (float strength : {0.5f, 5.0f, 3000.0f})
        for (BorderWrap wrap : {BorderWrap::Repeat, BorderWrap::Clamp})
            for (GreenAxis green : {GreenAxis::YUp, GreenAxis::YDown})
                for (bool invert : {false, true})
                    for (bool simd : {true, false}) {
                        auto options = withOptions(strength, HeightFilter::Central, wrap, green);
                        options.invert = invert;
                        options.simd = simd;
                        options.threads = 2;
                        options.lookup = GradientLookup::Never;
                        auto direct = heightToNormal<std::uint8_t>(height, options);
                        options.lookup = GradientLookup::Always;
                        auto looked = heightToNormal<std::uint8_t>(height, options);
                        ASSERT_EQ(looked.pixels, direct.pixels) << strength << " " << toString(wrap) << " "
                                                                << toString(green) << " " << invert << simd;
                        options.green = green == GreenAxis::YUp ? GreenAxis::YDown : GreenAxis::YUp;
                        // Twin: the table honours the options (a table built for the other axis differs).
                        EXPECT_NE(heightToNormal<std::uint8_t>(height, options).pixels, looked.pixels);
                        if (strength > 1000.0f)
                            saturated += std::size_t(std::count_if(looked.pixels.begin(), looked.pixels.end(),
                                                                   [](std::uint8_t c) { return c == 0 || c == 255; }));
                    }
    EXPECT_GT(saturated, 30000u); // measured 38664: the saturating strength does reach the ends of the codes
}

TEST(HeightToNormal, LargeImagesUseTheTableByDefaultWithTheSameBits) {
    Image8 height = randomHeights(1024, 520, 13); // 532k texels: over the Auto threshold (2 x 511²)
    auto options = withOptions(4.0f);
    ASSERT_TRUE((usesGradientTable<std::uint8_t, std::uint8_t>(1024, 520, options)));
    // Twins: below the threshold, another filter, another output depth, or Never: computed texel by texel.
    EXPECT_FALSE((usesGradientTable<std::uint8_t, std::uint8_t>(1024, 509, options)));
    EXPECT_FALSE((usesGradientTable<std::uint8_t, std::uint16_t>(1024, 520, options)));
    EXPECT_FALSE((usesGradientTable<std::uint16_t, std::uint8_t>(1024, 520, options)));
    EXPECT_FALSE((usesGradientTable<std::uint8_t, std::uint8_t>(1024, 520, withOptions(4.0f, HeightFilter::Sobel))));
    auto automatic = heightToNormal<std::uint8_t>(height, options);
    options.lookup = GradientLookup::Never;
    EXPECT_EQ(automatic.pixels, heightToNormal<std::uint8_t>(height, options).pixels);
    options.lookup = GradientLookup::Always;
    options.strength = 4.5f; // twin: another strength is another table
    EXPECT_NE(automatic.pixels, heightToNormal<std::uint8_t>(height, options).pixels);
}

TEST(HeightToNormal, InvertIsTheNegatedHeightMapAndChannelPicksTheChannel) {
    Image8 height = randomHeights(20, 20, 3), negated = height;
    for (auto& v : negated.pixels) v = std::uint8_t(255 - v);
    auto options = withOptions(6.0f);
    auto plain = heightToNormal<std::uint8_t>(height, options);
    options.invert = true;
    EXPECT_EQ(heightToNormal<std::uint8_t>(height, options).pixels, heightToNormal<std::uint8_t>(negated, withOptions(6.0f)).pixels);
    EXPECT_NE(heightToNormal<std::uint8_t>(height, options).pixels, plain.pixels); // twin
    Image8 rgb(20, 20, 3, 9);
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x) rgb.at(x, y, 2) = height.at(x, y);
    auto blue = withOptions(6.0f);
    blue.channel = 2;
    EXPECT_EQ(heightToNormal<std::uint8_t>(rgb, blue).pixels, plain.pixels);
    blue.channel = 0;
    EXPECT_NE(heightToNormal<std::uint8_t>(rgb, blue).pixels, plain.pixels); // twin: red is flat
}

// ---- degenerate and bad input -----------------------------------------------------------------------------

TEST(HeightToNormal, OneTexelWideMapsHaveNoSlopeAcrossTheirShortSide) {
    Image8 column(1, 9, 1), row(9, 1, 1);
    for (int i = 0; i < 9; ++i) column.at(0, i) = row.at(i, 0) = std::uint8_t(10 * i);
    for (BorderWrap wrap : {BorderWrap::Repeat, BorderWrap::Clamp}) {
        auto nc = heightToNormal<float>(column, withOptions(25.5f, HeightFilter::Sobel, wrap));
        auto nr = heightToNormal<float>(row, withOptions(25.5f, HeightFilter::Sobel, wrap));
        glm::dvec3 alongRows = glm::normalize(glm::dvec3(0, 1, 1)), alongX = glm::normalize(glm::dvec3(-1, 0, 1));
        EXPECT_LT(angleBetween(alongRows, decodeTexel(nc, 0, 4)), 1e-6);
        EXPECT_LT(angleBetween(alongX, decodeTexel(nr, 4, 0)), 1e-6);
        EXPECT_EQ(nc.at(0, 4, 0), 0.0f);
        EXPECT_EQ(nr.at(4, 0, 1), 0.0f);
    }
}

TEST(HeightToNormal, RejectsEmptyNonFiniteAndNonsenseWithAnErrorThatSaysWhere) {
    auto message = [](auto&& call) {
        try {
            call();
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message([] { heightToNormal<std::uint8_t>(Image8(), HeightToNormalOptions{}); }).find("empty (0x0)"), std::string::npos);
    ImageF withNaN(6, 5, 1, 0.5f);
    withNaN.at(3, 2) = std::nanf("");
    EXPECT_NE(message([&] { heightToNormal<std::uint8_t>(withNaN, HeightToNormalOptions{}); }).find("NaN) at texel (3, 2)"), std::string::npos);
    ImageF withInf(6, 5, 1, 0.5f);
    withInf.at(5, 4) = -INFINITY;
    EXPECT_NE(message([&] { heightToNormal<std::uint8_t>(withInf, HeightToNormalOptions{}); }).find("Inf) at texel (5, 4)"), std::string::npos);
    HeightToNormalOptions badChannel;
    badChannel.channel = 1;
    EXPECT_NE(message([&] { heightToNormal<std::uint8_t>(Image8(4, 4, 1), badChannel); }).find("channel 1"), std::string::npos);
    for (float strength : {0.0f, -1.0f, NAN, 2e6f}) {
        HeightToNormalOptions bad;
        bad.strength = strength;
        EXPECT_NE(message([&] { heightToNormal<std::uint8_t>(Image8(4, 4, 1), bad); }).find("strength"), std::string::npos);
    }
    Image8 lying(4, 4, 1);
    lying.pixels.resize(3);
    EXPECT_NE(message([&] { heightToNormal<std::uint8_t>(lying, HeightToNormalOptions{}); }).find("does not match"), std::string::npos);
    // Huge but finite float heights do not overflow into NaN: the float path runs in double.
    ImageF cliff(4, 4, 1, 0.0f);
    cliff.at(2, 1) = 3e38f;
    auto n = heightToNormal<float>(cliff, withOptions(1e6f));
    for (float v : n.pixels) ASSERT_TRUE(std::isfinite(v));
    EXPECT_EQ(message([&] { heightToNormal<std::uint8_t>(cliff, withOptions(1e6f)); }), "no error");
}

} // namespace
} // namespace wrinkle
