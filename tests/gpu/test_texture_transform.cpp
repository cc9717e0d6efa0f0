// KHR_texture_transform on a hand-written quad: a texture drawn through an offset, a rotation or a scale must
// look like the same texture pre-transformed by the test (texel permutations worked out by hand below, not by
// core/texture_transform.h) and drawn without one; the twin reads the file with the old rule (transforms
// ignored). A rotated normal texture must light like the pre-rotated map, whose texels the test also turns
// (x, y) -> (y, -x); its twin skips turning the texel frame (--variant unrotated-normal-frame).
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "core/procedural_textures.h"
#include "gpu/gpu_fixture.h"
#include "io/image_io.h"
#include "support/gltf_quad.h"
#include "support/test_env.h"

namespace wrinkle::test {
namespace {

constexpr int kSize = 96;
constexpr int kTexels = 64;
using Json = GltfBuilder::Json;

// An asymmetric colour texture: red grows with x, green with y, blue a checker of 8-texel squares.
Image8 colourTexture() {
    Image8 image(kTexels, kTexels, 4, 255);
    for (int y = 0; y < kTexels; ++y)
        for (int x = 0; x < kTexels; ++x) {
            image.at(x, y, 0) = std::uint8_t(x * 4);
            image.at(x, y, 1) = std::uint8_t(y * 4);
            image.at(x, y, 2) = ((x / 8 + y / 8) % 2) ? 230 : 20;
        }
    return image;
}

// out(x, y) = in(source(x, y)): the pre-transformed texture, texel by texel.
Image8 permuted(const Image8& in, const std::function<glm::ivec2(int x, int y)>& source) {
    Image8 out(in.width, in.height, 4, 255);
    for (int y = 0; y < in.height; ++y)
        for (int x = 0; x < in.width; ++x) {
            glm::ivec2 s = source(x, y);
            for (int c = 0; c < 4; ++c) out.at(x, y, c) = in.at(s.x, s.y, c);
        }
    return out;
}

Json textureInfo(Json transform) {
    Json info = {{"index", 0}};
    if (!transform.is_null()) info["extensions"] = {{"KHR_texture_transform", transform}};
    return info;
}

} // namespace

class TextureTransform : public GpuTest {
  protected:
    Image8 draw(const std::filesystem::path& file, const std::string& mode, std::vector<std::string> extra = {}) {
        return renderFlags(quadViewArgs(file, mode, kSize, extra), kSize);
    }

    // The base colour through `transform` against `pretransformed` drawn plain, both unlit (the texel is the
    // pixel); `rule`: --texture-transform.
    compare::Metrics baseColour(const std::string& name, const Json& transform, const Image8& texture,
                                const Image8& pretransformed, const std::string& rule) {
        auto dir = outputDir("TextureTransform-" + name + "-" + rule);
        auto material = [](Json info) {
            return Json{{"pbrMetallicRoughness", {{"baseColorTexture", info}}},
                        {"extensions", {{"KHR_materials_unlit", Json::object()}}}};
        };
        Image8 transformed = draw(writeQuadFile(dir, material(textureInfo(transform)), {texture}, "transformed"),
                                  "fragment", {"--texture-transform", rule});
        Image8 expected = draw(writeQuadFile(dir, material(textureInfo(nullptr)), {pretransformed}, "pre"), "fragment");
        io::writeImage(dir / "transformed.png", transformed);
        io::writeImage(dir / "expected.png", expected);
        auto m = compare::compareImages(expected, transformed, compare::interiorMask(expected, transformed, 1));
        std::printf("%s (%s): %s\n", name.c_str(), rule.c_str(), compare::describe(m).c_str());
        return m;
    }

    // The offset, rotation and scale cases, each drawn with `rule`.
    std::vector<compare::Metrics> allCases(const std::string& rule) {
        const Image8 a = colourTexture();
        const int n = kTexels;
        std::vector<compare::Metrics> out;
        // offset (0.25, 0.5): uv' = uv + offset, a cyclic shift by (16, 32) texels (REPEAT).
        out.push_back(baseColour("offset", {{"offset", {0.25, 0.5}}}, a,
                                 permuted(a, [n](int x, int y) { return glm::ivec2((x + 16) % n, (y + 32) % n); }), rule));
        // rotation pi/2: u' = v, v' = -u (the spec's example: its lower-left quadrant, turned clockwise). At
        // texel centres u = (x + 0.5)/n: u' = (y + 0.5)/n, v' = 1 - (x + 0.5)/n, i.e. texel (y, n - 1 - x).
        out.push_back(baseColour("rotation", {{"rotation", M_PI / 2}}, a,
                                 permuted(a, [n](int x, int y) { return glm::ivec2(y, n - 1 - x); }), rule));
        // scale (2, 2): uv' = 2 uv reads a twice over, which is a tiled 2 x 2 into a 2n x 2n texture (same texel
        // coordinates 2n u - 0.5, same mip level, and its level 1 is a's level 1 tiled).
        Image8 tiled(2 * n, 2 * n, 4, 255);
        for (int y = 0; y < 2 * n; ++y)
            for (int x = 0; x < 2 * n; ++x)
                for (int c = 0; c < 4; ++c) tiled.at(x, y, c) = a.at(x % n, y % n, c);
        out.push_back(baseColour("scale", {{"scale", {2.0, 2.0}}}, a, tiled, rule));
        return out;
    }

    // A normal texture rotated by pi/2 against the pre-rotated map, lit from one side at a grazing angle.
    compare::Metrics rotatedNormalMap(const std::string& mode, const std::string& variant) {
        auto dir = outputDir("TextureTransform-normal-" + mode + "-" + variant);
        const Image8 a = makePatternNormalMap(Pattern::Rivets, kTexels, 6.0f);
        const int n = kTexels;
        // Texel (x, y) of the pre-rotated map reads a at (y, n - 1 - x) as above; its vector is turned too:
        // along +u the transformed v' falls (toward the image top, the texel frame's +y), along B (-v) u' falls
        // (the texel frame's -x), so T = B', B = -T' and n = nx T' + ny B' = (ny, -nx) in (T, B). Encoded:
        // x' = G, y' = 255 - R (exact: -(2c/255 - 1) = 2(255 - c)/255 - 1).
        Image8 pre = permuted(a, [n](int x, int y) { return glm::ivec2(y, n - 1 - x); });
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const std::uint8_t r = pre.at(x, y, 0), g = pre.at(x, y, 1);
                pre.at(x, y, 0) = g;
                pre.at(x, y, 1) = std::uint8_t(255 - r);
            }
        auto material = [](Json info) {
            return Json{{"normalTexture", info},
                        {"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.7, 0.6, 1.0}},
                                                  {"metallicFactor", 0.0}, {"roughnessFactor", 0.4}}}};
        };
        std::vector<std::string> light = {"--lights", "point pos=2.5,0.4,0.8 intensity=12"};
        std::vector<std::string> withVariant = light;
        withVariant.insert(withVariant.end(), {"--variant", variant});
        Image8 rotated = draw(writeQuadFile(dir, material(textureInfo({{"rotation", M_PI / 2}})), {a}, "rotated"), mode,
                              variant == "none" ? light : withVariant);
        Image8 expected = draw(writeQuadFile(dir, material(textureInfo(nullptr)), {pre}, "pre"), mode, light);
        io::writeImage(dir / "rotated.png", rotated);
        io::writeImage(dir / "expected.png", expected);
        auto m = compare::compareImages(expected, rotated, compare::interiorMask(expected, rotated, 1));
        std::printf("normal %s %s: %s\n", mode.c_str(), variant.c_str(), compare::describe(m).c_str());
        return m;
    }
};

TEST_F(TextureTransform, OffsetRotationScaleMatchThePretransformedTexture) {
    // Measured 0 mean, max 0 for all three (the same texel coordinates and mip levels): bound half a step.
    auto cases = allCases("spec");
    for (std::size_t i = 0; i < cases.size(); ++i) {
        EXPECT_LE(cases[i].meanAbs, 0.5) << i << ": " << compare::describe(cases[i]);
        EXPECT_GT(cases[i].pixels, kSize * kSize / 2) << i;
    }
}

TEST_F(TextureTransform, MustFailTwinTransformIgnored) {
    // Measured 79, 119 and 77 mean.
    for (const compare::Metrics& m : allCases("ignored")) EXPECT_GT(m.meanAbs, 0.5) << compare::describe(m);
}

TEST_F(TextureTransform, RotatedNormalTextureLightsLikeThePrerotatedMap) {
    for (const char* mode : {"normalmap-tangent", "normalmap-object"}) {
        auto m = rotatedNormalMap(mode, "none");
        // Measured 0.000 mean, max 1 (one pixel) in both modes: bound half a step.
        EXPECT_LE(m.meanAbs, 0.5) << mode << ": " << compare::describe(m);
        EXPECT_GT(m.pixels, kSize * kSize / 2) << mode;
    }
}

TEST_F(TextureTransform, MustFailTwinNormalFrameNotRotated) {
    for (const char* mode : {"normalmap-tangent", "normalmap-object"}) {
        auto m = rotatedNormalMap(mode, "unrotated-normal-frame");
        // Measured 33.5 mean in both modes: the rivets lit from a quarter turn away.
        EXPECT_GT(m.meanAbs, 0.5) << mode << ": " << compare::describe(m);
    }
}

} // namespace wrinkle::test
