// glTF 2.0 §3.7.2.1 and §3.9.2 beyond the first uv set: a texture reading TEXCOORD_1 (by its texCoord, or by
// KHR_texture_transform's override) must look like the same texture read through TEXCOORD_0 holding those uvs;
// COLOR_0 (float VEC3, unsigned byte and unsigned short normalised VEC4) multiplies the base colour, checked
// against the hand-worked product. Twins: the override ignored (--texture-transform ignored: the first set is
// read), and the vertex colours ignored (--vertex-colors ignored, the old rule).
#include <array>
#include <cstdio>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "compare/metrics.h"
#include "core/srgb.h"
#include "gpu/gpu_fixture.h"
#include "io/image_io.h"
#include "support/gltf_quad.h"
#include "support/test_env.h"

namespace wrinkle::test {
namespace {

constexpr int kSize = 96;
using Json = GltfBuilder::Json;
const glm::vec3 kBase{0.9f, 0.8f, 0.7f};

// Red grows with x, green with y: any other uv mapping shows.
Image8 gradient() {
    Image8 image(32, 32, 4, 255);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) image.at(x, y, 0) = std::uint8_t(x * 8), image.at(x, y, 1) = std::uint8_t(y * 8);
    return image;
}

// One RGBA value for each of the quad's four vertices.
template <typename T>
std::vector<T> fourTimes(std::array<T, 4> rgba) {
    std::vector<T> out(16);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = rgba[i % 4];
    return out;
}

struct QuadFile {
    std::vector<float> uv0, uv1;  // uv1 empty: no TEXCOORD_1
    Json baseColorTexture;        // null: none
    std::function<void(GltfBuilder&, Json&)> color; // adds COLOR_0 to the attributes
};

// The unit quad of gltf_builder.h scaled to [-1, 1]^2, unlit (the pixel is the base colour), with a flat normal
// texture read through TEXCOORD_0 (what the first uv set and the tangents are built from).
std::filesystem::path write(const std::filesystem::path& dir, const std::string& name, const QuadFile& f) {
    QuadData q;
    GltfBuilder b;
    Json attributes = {{"POSITION", b.floats(q.positions, "VEC3")}, {"NORMAL", b.floats(q.normals, "VEC3")},
                       {"TEXCOORD_0", b.floats(f.uv0, "VEC2")}};
    if (!f.uv1.empty()) attributes["TEXCOORD_1"] = b.floats(f.uv1, "VEC2");
    if (f.color) f.color(b, attributes);
    Json primitive = GltfBuilder::primitive(attributes, b.add(q.indices, 5125, "SCALAR"));
    primitive["material"] = 0;
    b.mesh({primitive});
    b.scene({b.node({{"mesh", 0}, {"translation", {-1.0, -1.0, 0.0}}, {"scale", {2.0, 2.0, 2.0}}})});
    io::writeImage(dir / (name + "-albedo.png"), gradient());
    Image8 flat(4, 4, 4, 255);
    for (std::size_t i = 0; i < flat.pixels.size(); i += 4) flat.pixels[i] = flat.pixels[i + 1] = 128;
    io::writeImage(dir / (name + "-normal.png"), flat);
    b.doc()["images"] = Json::array({Json{{"uri", name + "-albedo.png"}}, Json{{"uri", name + "-normal.png"}}});
    b.doc()["textures"] = Json::array({Json{{"source", 0}}, Json{{"source", 1}}});
    Json pbr = {{"baseColorFactor", {kBase.r, kBase.g, kBase.b, 1.0}}};
    if (!f.baseColorTexture.is_null()) pbr["baseColorTexture"] = f.baseColorTexture;
    b.doc()["materials"] = Json::array({Json{{"pbrMetallicRoughness", pbr},
                                             {"normalTexture", {{"index", 1}, {"texCoord", 0}}},
                                             {"extensions", {{"KHR_materials_unlit", Json::object()}}}}});
    return b.write(dir, name);
}

} // namespace

class VertexExtras : public GpuTest {
  protected:
    Image8 draw(const std::filesystem::path& file, const std::string& mode, std::vector<std::string> extra = {}) {
        extra.insert(extra.end(), {"--tonemap", "none"});
        return renderFlags(quadViewArgs(file, mode, kSize, extra), kSize);
    }

    // The base colour through TEXCOORD_1 (u mirrored there), asked for as `how`, against TEXCOORD_0 holding
    // the mirrored uvs.
    compare::Metrics secondSet(const std::string& how, const std::string& rule) {
        auto dir = outputDir("VertexExtras-uv1-" + how + "-" + rule);
        const std::vector<float> uv = QuadData{}.uvs;
        std::vector<float> mirrored = uv;
        for (std::size_t i = 0; i < mirrored.size(); i += 2) mirrored[i] = 1.0f - mirrored[i];
        Json info = how == "texCoord" ? Json{{"index", 0}, {"texCoord", 1}}
                                      : Json{{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"texCoord", 1}}}}}};
        Image8 second = draw(write(dir, "second", {uv, mirrored, info, {}}), "fragment", {"--texture-transform", rule});
        Image8 expected = draw(write(dir, "first", {mirrored, {}, {{"index", 0}}, {}}), "fragment");
        io::writeImage(dir / "second.png", second);
        io::writeImage(dir / "expected.png", expected);
        auto m = compare::compareImages(expected, second, compare::interiorMask(expected, second, 1));
        std::printf("TEXCOORD_1 by %s (%s): %s\n", how.c_str(), rule.c_str(), compare::describe(m).c_str());
        EXPECT_GT(m.pixels, kSize * kSize / 2);
        return m;
    }

    // The quad with one COLOR_0 on every vertex, in `format`; the largest channel difference from the
    // hand-worked base colour x vertex colour over the interior, in 8-bit steps.
    float colourError(const std::string& format, const std::string& mode, const std::string& rule) {
        auto dir = outputDir("VertexExtras-color-" + format + "-" + mode + "-" + rule);
        glm::vec3 colour;
        std::function<void(GltfBuilder&, Json&)> add;
        if (format == "float-vec3") {
            colour = {0.2f, 0.6f, 0.9f};
            add = [&](GltfBuilder& b, Json& a) {
                std::vector<float> c;
                for (int v = 0; v < 4; ++v) c.insert(c.end(), {colour.r, colour.g, colour.b});
                a["COLOR_0"] = b.floats(c, "VEC3");
            };
        } else if (format == "unorm8-vec4") {
            colour = glm::vec3(200, 100, 50) / 255.0f;
            add = [](GltfBuilder& b, Json& a) {
                a["COLOR_0"] = b.add(fourTimes<std::uint8_t>({200, 100, 50, 255}), 5121, "VEC4", true);
            };
        } else {
            colour = glm::vec3(19661, 52428, 6554) / 65535.0f;
            add = [](GltfBuilder& b, Json& a) {
                a["COLOR_0"] = b.add(fourTimes<std::uint16_t>({19661, 52428, 6554, 65535}), 5123, "VEC4", true);
            };
        }
        Image8 image = draw(write(dir, "quad", {QuadData{}.uvs, {}, nullptr, add}), mode, {"--vertex-colors", rule});
        io::writeImage(dir / "image.png", image);
        const glm::vec3 want = 255.0f * srgbEncode(kBase * colour);
        const compare::Mask interior = compare::interiorMask(image, image, 1);
        EXPECT_GT(compare::count(interior), kSize * kSize / 2);
        float worst = 0.0f;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x)
                if (interior[std::size_t(y) * kSize + std::size_t(x)])
                    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(float(image.at(x, y, c)) - want[c]));
        std::printf("COLOR_0 %s in %s (%s): worst %.2f steps\n", format.c_str(), mode.c_str(), rule.c_str(), worst);
        return worst;
    }
};

TEST_F(VertexExtras, ATextureOnTexcoord1LooksLikeThoseUvsOnTexcoord0) {
    for (const char* how : {"texCoord", "transform-override"}) {
        auto m = secondSet(how, "spec");
        EXPECT_LE(m.meanAbs, 0.5) << how << ": " << compare::describe(m); // measured 0.000, max 0, both ways
    }
}

TEST_F(VertexExtras, MustFailTwinTheOverrideIgnoredReadsTheFirstSet) {
    auto m = secondSet("transform-override", "ignored");
    EXPECT_GT(m.meanAbs, 0.5) << compare::describe(m); // measured 39.4
}

TEST_F(VertexExtras, VertexColoursMultiplyTheBaseColourInEveryFormat) {
    for (const char* format : {"float-vec3", "unorm8-vec4", "unorm16-vec4"})
        for (const char* mode : {"fragment", "vertex", "normalmap-tangent"})
            // Measured worst 0.35-0.42 steps (the hand-worked value unrounded) in every format and mode.
            EXPECT_LE(colourError(format, mode, "multiply"), 1.0f) << format << " " << mode;
}

TEST_F(VertexExtras, MustFailTwinVertexColoursIgnored) {
    for (const char* format : {"float-vec3", "unorm8-vec4", "unorm16-vec4"})
        EXPECT_GT(colourError(format, "fragment", "ignored"), 1.0f) << format; // measured 114-143 steps
}

} // namespace wrinkle::test
