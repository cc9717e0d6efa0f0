// io::loadGltf's second vertex stream (glTF 2.0 §3.7.2.1): COLOR_0 as float, unsigned byte and unsigned short
// normalised, VEC3 or VEC4, into VertexExtras::color; a second uv set a material reads into ::uv1; both kept
// vertex for vertex through the flat-normal unweld; a COLOR_0 the spec does not allow costs the colours with a
// warning, not the model. The twin: --vertex-colors ignored leaves the stream out.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "io/gltf/loader.h"
#include "support/gltf_builder.h"
#include "support/test_env.h"

namespace wrinkle::io {
namespace {

using test::GltfBuilder;
using Json = GltfBuilder::Json;

// The quad without NORMAL (so the loader unwelds it into 6 flat-shaded vertices) with `color` as COLOR_0, and
// TEXCOORD_1 = (u, 1 - v) read by the base colour while the normal texture reads TEXCOORD_0.
template <typename T>
std::filesystem::path colouredQuad(const std::string& name, const std::vector<T>& color, int type,
                                   const std::string& shape, bool normalized) {
    test::QuadData q;
    GltfBuilder b;
    std::vector<float> uv1 = q.uvs;
    for (std::size_t i = 1; i < uv1.size(); i += 2) uv1[i] = 1.0f - uv1[i];
    Json attributes = {{"POSITION", b.floats(q.positions, "VEC3")}, {"TEXCOORD_0", b.floats(q.uvs, "VEC2")},
                       {"TEXCOORD_1", b.floats(uv1, "VEC2")}, {"COLOR_0", b.add(color, type, shape, normalized)}};
    Json primitive = GltfBuilder::primitive(attributes, b.add(q.indices, 5125, "SCALAR"));
    primitive["material"] = 0;
    b.mesh({primitive});
    b.scene({b.node({{"mesh", 0}})});
    b.doc()["images"] = Json::array({Json{{"uri", "missing.png"}}});
    b.doc()["textures"] = Json::array({Json{{"source", 0}}});
    Json base = {{"baseColorTexture", {{"index", 0}, {"texCoord", 1}}}};
    b.doc()["materials"] = Json::array({Json{{"pbrMetallicRoughness", base}, {"normalTexture", {{"index", 0}}}}});
    return b.write(test::outputDir("GltfVertexExtras-" + name), name); // a folder per test: they run in parallel
}

GltfLoadOptions geometryOnly() {
    GltfLoadOptions o;
    o.decodeTextures = false; // the image does not exist: geometry only
    return o;
}

// Every converted vertex's colour and uv1 must be those of the file vertex at its position.
void expectExtras(const GltfScene& scene, const std::vector<glm::vec4>& colours) {
    ASSERT_EQ(scene.primitives.size(), 1u);
    const GltfPrimitive& p = scene.primitives[0];
    EXPECT_EQ(p.uvSet, 0);
    EXPECT_EQ(p.secondUvSet, 1);
    const Mesh& m = *p.mesh;
    ASSERT_EQ(m.vertices.size(), 6u); // unwelded: two flat triangles
    ASSERT_EQ(m.extras.size(), m.vertices.size());
    test::QuadData q;
    for (std::size_t v = 0; v < m.vertices.size(); ++v) {
        std::size_t source = 0;
        for (std::size_t i = 0; i < 4; ++i)
            if (m.vertices[v].position == glm::vec3(q.positions[3 * i], q.positions[3 * i + 1], q.positions[3 * i + 2]))
                source = i;
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(m.extras[v].color[c], colours[source][c], 1e-6f) << v << " " << c;
        EXPECT_EQ(m.extras[v].uv1, glm::vec2(q.uvs[2 * source], 1.0f - q.uvs[2 * source + 1])) << v;
    }
}

TEST(GltfVertexExtras, ColoursInEveryAllowedFormatAndTheSecondUvSetFollowTheirVertices) {
    const std::vector<std::uint8_t> u8 = {255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 0, 51, 102, 153, 255};
    expectExtras(loadGltf(colouredQuad("u8", u8, 5121, "VEC4", true), geometryOnly()),
                 {{1, 0, 0, 1}, {0, 1, 0, 128 / 255.0f}, {0, 0, 1, 0}, {0.2f, 0.4f, 0.6f, 1}});
    const std::vector<std::uint16_t> u16 = {65535, 0, 0, 65535, 0, 65535, 0, 0, 0, 0, 65535, 65535, 0, 0, 0, 65535};
    expectExtras(loadGltf(colouredQuad("u16", u16, 5123, "VEC4", true), geometryOnly()),
                 {{1, 0, 0, 1}, {0, 1, 0, 0}, {0, 0, 1, 1}, {0, 0, 0, 1}});
    const std::vector<float> f3 = {0.5f, 0.25f, 1, 0, 0, 0, 1, 1, 1, 0.1f, 0.2f, 0.3f};
    expectExtras(loadGltf(colouredQuad("f3", f3, 5126, "VEC3", false), geometryOnly()),
                 {{0.5f, 0.25f, 1, 1}, {0, 0, 0, 1}, {1, 1, 1, 1}, {0.1f, 0.2f, 0.3f, 1}});
}

TEST(GltfVertexExtras, ASignedByteColourIsDroppedWithAWarningNotTheModel) {
    const std::vector<std::int8_t> s8(16, 64);
    GltfScene scene = loadGltf(colouredQuad("s8", s8, 5120, "VEC4", true), geometryOnly());
    bool warned = false;
    for (const std::string& w : scene.warnings) warned = warned || w.find("drawn without vertex colours") != std::string::npos;
    EXPECT_TRUE(warned);
    ASSERT_EQ(scene.primitives[0].mesh->extras.size(), 6u); // the second uv set stays
    EXPECT_EQ(scene.primitives[0].mesh->extras[0].color, glm::vec4(1.0f));
}

TEST(GltfVertexExtras, MustFailTwinVertexColoursIgnoredLeaveTheDefault) {
    const std::vector<std::uint8_t> u8(16, 0);
    GltfLoadOptions options = geometryOnly();
    options.vertexColors = false;
    GltfScene scene = loadGltf(colouredQuad("ignored", u8, 5121, "VEC4", true), options);
    ASSERT_EQ(scene.primitives[0].mesh->extras.size(), 6u);
    EXPECT_NE(scene.primitives[0].mesh->extras[0].color, glm::vec4(0.0f)); // white: the black file colours unread
}

} // namespace
} // namespace wrinkle::io
