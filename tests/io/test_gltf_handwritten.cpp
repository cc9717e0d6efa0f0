// io::loadGltf on small glTF files written by the test (glTF 2.0 §3.6.2 accessors and byteStride, §3.7.2.1
// topology and missing normals, §3.7.3 node transforms, §3.11 normalised integers): every layout the
// loader converts gives the same triangles, and what it cannot draw is refused with one line naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/error.h"
#include "io/gltf/loader.h"
#include "support/gltf_builder.h"
#include "support/test_env.h"

namespace wrinkle::io {
namespace {

namespace fs = std::filesystem;
using test::GltfBuilder;
using Json = GltfBuilder::Json;

constexpr int kFloat = 5126, kU8 = 5121, kU16 = 5123, kU32 = 5125;

using test::errorOf;

// The quad as one primitive of mesh 0 (float attributes, u32 indices); returns the builder for more.
GltfBuilder quadFile(int indexType = kU32) {
    test::QuadData q;
    GltfBuilder b;
    Json attributes = {{"POSITION", b.floats(q.positions, "VEC3")},
                       {"NORMAL", b.floats(q.normals, "VEC3")},
                       {"TEXCOORD_0", b.floats(q.uvs, "VEC2")}};
    int indices = -1;
    if (indexType == kU8) indices = b.add(std::vector<std::uint8_t>(q.indices.begin(), q.indices.end()), kU8, "SCALAR");
    if (indexType == kU16) indices = b.add(std::vector<std::uint16_t>(q.indices.begin(), q.indices.end()), kU16, "SCALAR");
    if (indexType == kU32) indices = b.add(q.indices, kU32, "SCALAR");
    b.mesh({GltfBuilder::primitive(attributes, indices)});
    return b;
}

void expectQuad(const GltfScene& scene) {
    ASSERT_EQ(scene.primitives.size(), 1u);
    const Mesh& m = *scene.primitives[0].mesh;
    test::QuadData q;
    ASSERT_EQ(m.vertices.size(), 4u);
    EXPECT_EQ(m.indices, q.indices);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(m.vertices[i].position, glm::vec3(q.positions[3 * i], q.positions[3 * i + 1], q.positions[3 * i + 2]));
        EXPECT_EQ(m.vertices[i].uv, glm::vec2(q.uvs[2 * i], q.uvs[2 * i + 1]));
        // T = dP/du = +x; the bitangent -dP/dv = +y = cross(N, T): w = +1.
        EXPECT_NEAR(glm::length(glm::vec3(m.vertices[i].tangent) - glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
        EXPECT_EQ(m.vertices[i].tangent.w, 1.0f);
    }
    EXPECT_EQ(scene.primitives[0].tangents, TangentSource::Generated);
}

TEST(GltfHandwritten, IndexWidthsU8U16U32AndNonIndexedGiveTheSameQuad) {
    auto dir = test::outputDir("GltfHandwritten_indices");
    for (int type : {kU8, kU16, kU32}) {
        SCOPED_TRACE(type);
        GltfBuilder b = quadFile(type);
        b.node({{"mesh", 0}});
        b.scene({0});
        expectQuad(loadGltf(b.write(dir, "quad" + std::to_string(type))));
    }
    // Non-indexed: the 6 corners spelled out; the loader numbers them 0..5.
    test::QuadData q;
    std::vector<float> p, n, uv;
    for (std::uint32_t i : q.indices) {
        p.insert(p.end(), {q.positions[3 * i], q.positions[3 * i + 1], q.positions[3 * i + 2]});
        n.insert(n.end(), {0.0f, 0.0f, 1.0f});
        uv.insert(uv.end(), {q.uvs[2 * i], q.uvs[2 * i + 1]});
    }
    GltfBuilder b;
    b.mesh({GltfBuilder::primitive(
        {{"POSITION", b.floats(p, "VEC3")}, {"NORMAL", b.floats(n, "VEC3")}, {"TEXCOORD_0", b.floats(uv, "VEC2")}})});
    GltfScene scene = loadGltf(b.write(dir, "nonindexed")); // no nodes, no scenes: each mesh drawn once
    ASSERT_EQ(scene.draws.size(), 1u);
    EXPECT_EQ(scene.primitives[0].mesh->indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(scene.primitives[0].mesh->vertices[4].position, glm::vec3(1, 1, 0));
}

TEST(GltfHandwritten, InterleavedByteStrideAndNormalisedIntegerTexcoords) {
    auto dir = test::outputDir("GltfHandwritten_stride");
    test::QuadData q;
    // position (12 bytes), normal (12), u16 normalised uv (4), 4 bytes padding: stride 32.
    std::vector<std::uint8_t> interleaved(4 * 32, 0xAB);
    for (std::size_t i = 0; i < 4; ++i) {
        std::memcpy(&interleaved[32 * i], &q.positions[3 * i], 12);
        std::memcpy(&interleaved[32 * i + 12], &q.normals[3 * i], 12);
        std::uint16_t uv[2] = {std::uint16_t(q.uvs[2 * i] * 65535.0f), std::uint16_t(q.uvs[2 * i + 1] * 65535.0f)};
        std::memcpy(&interleaved[32 * i + 24], uv, 4);
    }
    GltfBuilder b;
    int view = b.view(interleaved.data(), interleaved.size(), 32);
    Json attributes = {{"POSITION", b.accessor(view, kFloat, 4, "VEC3", 0)},
                       {"NORMAL", b.accessor(view, kFloat, 4, "VEC3", 12)},
                       {"TEXCOORD_0", b.accessor(view, kU16, 4, "VEC2", 24, true)}};
    b.mesh({GltfBuilder::primitive(attributes, b.add(q.indices, kU32, "SCALAR"))});
    expectQuad(loadGltf(b.write(dir, "interleaved")));

    // u8 normalised uvs: 255 is exactly 1.0 (§3.11: c / 255).
    GltfBuilder u8;
    std::vector<std::uint8_t> uvs;
    for (float v : q.uvs) uvs.push_back(std::uint8_t(v * 255.0f));
    u8.mesh({GltfBuilder::primitive({{"POSITION", u8.floats(q.positions, "VEC3")},
                                     {"NORMAL", u8.floats(q.normals, "VEC3")},
                                     {"TEXCOORD_0", u8.add(uvs, kU8, "VEC2", true)}},
                                    u8.add(q.indices, kU32, "SCALAR"))});
    expectQuad(loadGltf(u8.write(dir, "u8uv")));
}

TEST(GltfHandwritten, StripsAndFansBecomeCounterClockwiseTriangleListsAndLinesAreRefused) {
    auto dir = test::outputDir("GltfHandwritten_modes");
    // A strip 0-1-2-3 over the quad's corners in zig-zag order and a fan around corner 0, both facing +z.
    const std::vector<float> strip = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0};
    const std::vector<float> fan = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, -1, 0.5f, 0};
    for (int mode : {5, 6}) {
        GltfBuilder b;
        b.mesh({GltfBuilder::primitive({{"POSITION", b.floats(mode == 5 ? strip : fan, "VEC3")}}, -1, mode)});
        GltfLoadOptions smooth;
        smooth.missingNormals = MissingNormals::Smooth; // keeps the vertices shared, so indices can be checked
        GltfScene scene = loadGltf(b.write(dir, "mode" + std::to_string(mode)), smooth);
        const Mesh& m = *scene.primitives.at(0).mesh;
        ASSERT_EQ(m.triangleCount(), 3u) << "mode " << mode;
        if (mode == 5) EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3, 2, 3, 4}));
        else EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0}));
        for (std::size_t t = 0; t < m.triangleCount(); ++t) {
            const auto& v = m.vertices;
            glm::vec3 face = glm::cross(v[m.indices[3 * t + 1]].position - v[m.indices[3 * t]].position,
                                        v[m.indices[3 * t + 2]].position - v[m.indices[3 * t]].position);
            EXPECT_GT(face.z, 0.0f) << "mode " << mode << " triangle " << t << " is wound clockwise";
        }
        for (const Vertex& v : m.vertices) EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f);
        EXPECT_EQ(scene.primitives[0].tangents, TangentSource::None); // no uvs
    }
    for (int mode : {0, 1, 2, 3}) {
        GltfBuilder b;
        b.mesh({GltfBuilder::primitive({{"POSITION", b.floats(strip, "VEC3")}}, -1, mode)});
        fs::path path = b.write(dir, "line" + std::to_string(mode));
        std::string error = errorOf([&] { loadGltf(path); });
        EXPECT_EQ(error.rfind(path.string() + ": ", 0), 0u) << error;
        EXPECT_NE(error.find("mode " + std::to_string(mode)), std::string::npos) << error;
        EXPECT_EQ(error.find('\n'), std::string::npos);
    }
}

TEST(GltfHandwritten, MissingNormalsAreFlatPerTriangle) {
    auto dir = test::outputDir("GltfHandwritten_flat");
    // A roof: two triangles meeting at a ridge at 90 degrees, sharing two vertices.
    const std::vector<float> p = {0, 0, 0, 1, 0, 0, 1, 1, 1, 0, 1, 1, 1, 2, 0, 0, 2, 0};
    const std::vector<std::uint16_t> idx = {0, 1, 2, 0, 2, 3, 3, 2, 4, 3, 4, 5};
    GltfBuilder b;
    b.mesh({GltfBuilder::primitive({{"POSITION", b.floats(p, "VEC3")}}, b.add(idx, kU16, "SCALAR"))});
    GltfScene scene = loadGltf(b.write(dir, "roof"));
    const Mesh& m = *scene.primitives.at(0).mesh;
    ASSERT_EQ(m.vertices.size(), 12u); // §3.7.2.1 flat normals: each triangle its own vertices
    const float s = 1.0f / std::sqrt(2.0f);
    for (std::size_t i = 0; i < 12; ++i) {
        glm::vec3 expected = i < 6 ? glm::vec3(0, -s, s) : glm::vec3(0, s, s);
        EXPECT_NEAR(glm::length(m.vertices[i].normal - expected), 0.0f, 1e-6f) << "vertex " << i;
    }
    // Must-fail twin: the loader's other rule, smooth normals, keeps the 6 vertices and bends the ridge's
    // normals to +z, the average of the two faces.
    GltfLoadOptions smooth;
    smooth.missingNormals = MissingNormals::Smooth;
    GltfScene smoothScene = loadGltf(b.write(dir, "roofSmooth"), smooth); // held: the mesh lives in it
    const Mesh& welded = *smoothScene.primitives.at(0).mesh;
    ASSERT_EQ(welded.vertices.size(), 6u);
    EXPECT_NEAR(glm::length(welded.vertices[2].normal - glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
}

TEST(GltfHandwritten, NodeTransformsTrsMatrixAndMirroring) {
    auto dir = test::outputDir("GltfHandwritten_nodes");
    GltfBuilder b = quadFile();
    const glm::quat q = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
    int trs = b.node({{"mesh", 0},
                      {"translation", {1.0, 2.0, 3.0}},
                      {"rotation", {q.x, q.y, q.z, q.w}},
                      {"scale", {2.0, 2.0, 2.0}}});
    // Column-major matrix: a translation by (10, 0, 0) under the TRS parent.
    int matrix = b.node({{"mesh", 0}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10, 0, 0, 1}}});
    int mirror = b.node({{"mesh", 0}, {"scale", {-1.0, 1.0, 1.0}}});
    b.doc()["nodes"][trs]["children"] = {matrix};
    b.scene({trs, mirror});
    GltfScene scene = loadGltf(b.write(dir, "nodes"));
    ASSERT_EQ(scene.primitives.size(), 1u); // one primitive, converted once, drawn three times
    ASSERT_EQ(scene.draws.size(), 3u);

    const glm::mat4 expectedTrs = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)) * glm::mat4_cast(q) *
                                  glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
    const glm::mat4 expectedChild = expectedTrs * glm::translate(glm::mat4(1.0f), glm::vec3(10, 0, 0));
    auto near = [](const glm::mat4& a, const glm::mat4& e) {
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (std::abs(a[c][r] - e[c][r]) > 1e-5f) return false;
        return true;
    };
    EXPECT_TRUE(near(scene.draws[0].model, expectedTrs));
    EXPECT_TRUE(near(scene.draws[1].model, expectedChild));
    EXPECT_TRUE(near(scene.draws[2].model, glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1))));
    EXPECT_FALSE(scene.draws[0].mirrored);
    EXPECT_FALSE(scene.draws[1].mirrored);
    EXPECT_TRUE(scene.draws[2].mirrored);
    // The mirrored draw's mesh: same vertices, each triangle's winding reversed.
    const GltfPrimitive& p = scene.primitives[0];
    ASSERT_TRUE(p.mirrorMesh);
    EXPECT_EQ(p.mirrorMesh->indices, (std::vector<std::uint32_t>{0, 2, 1, 0, 3, 2}));
    // Bounds: the TRS quad spans x in [-1, 1], y in [2, 4]; the child is moved 20 along +y; the mirror [-1, 0].
    EXPECT_NEAR(scene.boundsMin.x, -1.0f, 1e-5f);
    EXPECT_NEAR(scene.boundsMax.x, 1.0f, 1e-5f);
    EXPECT_NEAR(scene.boundsMin.y, 0.0f, 1e-5f);
    EXPECT_NEAR(scene.boundsMax.y, 24.0f, 1e-5f);
    EXPECT_NEAR(scene.boundsMax.z, 3.0f, 1e-5f);
}

TEST(GltfHandwritten, LoopsInTheNodeTreeAreRefused) {
    auto dir = test::outputDir("GltfHandwritten_loops");
    for (int kind = 0; kind < 3; ++kind) {
        GltfBuilder b = quadFile();
        if (kind == 0) { // 0 -> 1 -> 0
            b.node({{"mesh", 0}, {"children", {1}}});
            b.node({{"children", {0}}});
            b.scene({0});
        } else if (kind == 1) { // 0 -> 0
            b.node({{"mesh", 0}, {"children", {0}}});
            b.scene({0});
        } else { // no scene, and every node is some node's child: no roots to walk from, still a loop
            b.node({{"mesh", 0}, {"children", {1}}});
            b.node({{"children", {2}}});
            b.node({{"children", {0}}});
        }
        fs::path path = b.write(dir, "loop" + std::to_string(kind));
        std::string error = errorOf([&] { loadGltf(path); });
        SCOPED_TRACE(error);
        EXPECT_EQ(error.rfind(path.string() + ": ", 0), 0u);
        EXPECT_NE(error.find("loop"), std::string::npos);
    }
}

} // namespace
} // namespace wrinkle::io

namespace wrinkle::io {

// Issue 13: one bad supplied tangent used to discard all of them. Now only the bad vertices are rebuilt.
TEST(GltfHandwritten, OneBadSuppliedTangentIsRepairedAndTheFilesOthersAreKept) {
    auto dir = test::outputDir("GltfOneBadTangent");
    test::QuadData q;
    // The file's tangents lean 30 degrees off dP/du = +x (a frame the builder would never make), w = +1;
    // vertex 2's is zero-length, vertex 3's has w = 0.5. (A NaN refuses the whole file: glTF-Validator's
    // ACCESSOR_INVALID_FLOAT is an error.)
    const float c = std::cos(0.5236f), s = std::sin(0.5236f);
    std::vector<float> tangents{c, s, 0, 1, c, s, 0, 1, 0, 0, 0, 1, c, s, 0, 0.5f};
    GltfBuilder b;
    Json attributes = {{"POSITION", b.floats(q.positions, "VEC3")},
                       {"NORMAL", b.floats(q.normals, "VEC3")},
                       {"TEXCOORD_0", b.floats(q.uvs, "VEC2")},
                       {"TANGENT", b.floats(tangents, "VEC4")}};
    b.mesh({GltfBuilder::primitive(attributes, b.add(q.indices, kU32, "SCALAR"))});
    auto path = b.write(dir, "bad_tangent");

    GltfScene scene = loadGltf(path);
    ASSERT_EQ(scene.primitives.size(), 1u);
    const Mesh& m = *scene.primitives[0].mesh;
    ASSERT_EQ(m.vertices.size(), 4u) << "repair must not change the topology";
    EXPECT_EQ(scene.primitives[0].tangents, TangentSource::Supplied);
    for (std::size_t i : {0u, 1u}) // kept exactly as the file has them
        EXPECT_EQ(m.vertices[i].tangent, glm::vec4(c, s, 0, 1)) << "vertex " << i;
    for (std::size_t i : {2u, 3u}) { // rebuilt: the builder's dP/du = +x
        EXPECT_NEAR(glm::length(glm::vec3(m.vertices[i].tangent) - glm::vec3(1, 0, 0)), 0.0f, 1e-6f) << i;
        EXPECT_EQ(m.vertices[i].tangent.w, 1.0f);
    }
    bool said = false;
    for (const auto& w : scene.warnings) said = said || w.find("2 of 4 TANGENT values") != std::string::npos;
    EXPECT_TRUE(said) << "the warning does not say how many were repaired";

    // The twin: the real loader told to regenerate (the old all-or-nothing outcome) loses the file's frames.
    GltfLoadOptions regenerate;
    regenerate.regenerateTangents = true;
    GltfScene rebuilt = loadGltf(path, regenerate);
    EXPECT_GT(glm::length(glm::vec3(rebuilt.primitives[0].mesh->vertices[0].tangent) - glm::vec3(c, s, 0)), 0.4f);
}

} // namespace wrinkle::io
