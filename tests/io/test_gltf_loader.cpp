// io::loadGltf on the Khronos sample models (glTF 2.0 §3.7.2.1 TANGENT, §3.9.3 normal textures): counts,
// decoded normal texture, bounds, supplied tangents kept exactly as the file stores them, and our
// regenerated tangents (DESIGN.md "UV origin and the bitangent's sign") measured against the supplied ones,
// with a must-fail twin built with the lecture's OpenGL uv origin.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/mikktspace.h"
#include "core/tangent_frames.h"
#include "io/gltf/loader.h"
#include "support/test_env.h"

namespace wrinkle::io {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// The raw float values of one attribute of mesh 0 primitive 0 in a .glb, read without the loader (so the
// test does not check the loader against itself): JSON chunk, BIN chunk, view offset and stride.
std::vector<float> rawGlbAttribute(const fs::path& path, const std::string& attribute, int components) {
    std::ifstream in(path, std::ios::binary);
    std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
    std::uint32_t jsonLength = 0, binLength = 0;
    std::memcpy(&jsonLength, bytes.data() + 12, 4);
    Json doc = Json::parse(bytes.begin() + 20, bytes.begin() + 20 + jsonLength);
    const char* bin = bytes.data() + 20 + jsonLength + 8;
    std::memcpy(&binLength, bytes.data() + 20 + jsonLength, 4);
    const Json& accessor = doc["accessors"][doc["meshes"][0]["primitives"][0]["attributes"][attribute].get<int>()];
    const Json& view = doc["bufferViews"][accessor["bufferView"].get<int>()];
    const std::size_t count = accessor["count"], stride = view.value("byteStride", 4u * std::size_t(components));
    const std::size_t offset = view.value("byteOffset", 0u) + accessor.value("byteOffset", 0u);
    EXPECT_EQ(accessor["componentType"], 5126);
    EXPECT_LE(offset + stride * (count - 1) + 4u * std::size_t(components), binLength);
    std::vector<float> out(count * std::size_t(components));
    for (std::size_t i = 0; i < count; ++i)
        std::memcpy(&out[i * std::size_t(components)], bin + offset + i * stride, 4u * std::size_t(components));
    return out;
}

const Mesh& onlyMesh(const GltfScene& scene) {
    EXPECT_EQ(scene.primitives.size(), 1u);
    return *scene.primitives.at(0).mesh;
}

// Measured on NormalTangentMirrorTest with MikkTSpace's frames (GCC 12): mean 0.003 deg, max 0.034 deg (the
// float acos below resolves no better: Khronos' tangents are MikkTSpace's to 0.0001 deg), every one of the
// 2770 handednesses agreeing (0 split vertices); the per-vertex average measured 0.0585 / 0.977. Bounds with a
// margin of about a fifth:
constexpr double kMeanAngleBound = 0.0036;
constexpr double kMaxAngleBound = 0.041;
constexpr double kSignRateBound = 0.999;

bool finite(glm::vec4 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w); }

TEST(GltfLoader, NormalTangentTestLoadsWithGeneratedTangentsAndItsNormalMap) {
    const fs::path path = test::sharedAsset("NormalTangentTest/NormalTangentTest.glb");
    GltfScene scene = loadGltf(path);
    ASSERT_EQ(scene.primitives.size(), 1u);
    ASSERT_EQ(scene.draws.size(), 1u); // node 0 -> node 1 -> mesh 0
    ASSERT_EQ(scene.materials.size(), 1u);
    const GltfPrimitive& p = scene.primitives[0];
    EXPECT_EQ(p.material, 0);
    EXPECT_EQ(p.tangents, TangentSource::Generated); // the file has no TANGENT
    EXPECT_FALSE(scene.draws[0].mirrored);
    EXPECT_FALSE(p.mirrorMesh);
    // 3983 vertices in the file; the builder may only add (split) vertices, never drop any.
    EXPECT_GE(p.mesh->vertices.size(), 3983u);
    EXPECT_EQ(p.mesh->vertices.size(), 3983u + p.splitVertices);
    EXPECT_EQ(p.mesh->indices.size(), 23322u);
    EXPECT_TRUE(p.mesh->hasUvs);
    EXPECT_TRUE(p.mesh->hasTangents);
    for (const Vertex& v : p.mesh->vertices) {
        ASSERT_TRUE(finite(v.tangent));
        ASSERT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-4f);
        ASSERT_NEAR(std::abs(v.tangent.w), 1.0f, 0.0f);
        ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
    }
    const GltfMaterial& m = scene.materials[0];
    ASSERT_TRUE(m.normal.image);
    EXPECT_EQ(m.normal.image->width, 2048);
    EXPECT_EQ(m.normal.image->height, 2048);
    EXPECT_EQ(m.normal.image->channels, 4);
    ASSERT_TRUE(m.baseColor.image);
    EXPECT_TRUE(m.doubleSided);
    // A tangent-space normal map points mostly along +Z: its mean blue channel is well above 128.
    double blue = 0.0;
    for (std::size_t i = 2; i < m.normal.image->pixels.size(); i += 4) blue += m.normal.image->pixels[i];
    blue /= double(m.normal.image->pixels.size() / 4);
    RecordProperty("normal_map_mean_blue", std::to_string(blue));
    EXPECT_GT(blue, 250.0); // measured 252.7 (a flat map would be 255)
    // Twin: the other texture the loader decoded, the base colour, is no normal map (measured mean blue 180.8).
    double baseBlue = 0.0;
    for (std::size_t i = 2; i < m.baseColor.image->pixels.size(); i += 4) baseBlue += m.baseColor.image->pixels[i];
    baseBlue /= double(m.baseColor.image->pixels.size() / 4);
    EXPECT_LT(baseBlue, 250.0);
    // The accessor's min/max, since both nodes have identity transforms.
    EXPECT_NEAR(scene.boundsMin.x, -1.11f, 1e-4f);
    EXPECT_NEAR(scene.boundsMin.y, -1.2f, 1e-4f);
    EXPECT_NEAR(scene.boundsMin.z, -0.01f, 1e-4f);
    EXPECT_NEAR(scene.boundsMax.x, 1.11f, 1e-4f);
    EXPECT_NEAR(scene.boundsMax.y, 0.95f, 1e-4f);
    EXPECT_NEAR(scene.boundsMax.z, 0.0805f, 1e-4f);
    std::printf("NormalTangentTest: %zu vertices (%zu split), %zu triangles, normal map %dx%d, %zu warnings\n",
                p.mesh->vertices.size(), p.splitVertices, p.mesh->triangleCount(), m.normal.image->width,
                m.normal.image->height, scene.warnings.size());
}

TEST(GltfLoader, OnlyTheTexturesTheDrawsReadAreDecoded) {
    // NormalTangentTest's three 2048² PNGs (base colour, metallic-roughness, normal), decoded ahead on every core.
    const fs::path path = test::sharedAsset("NormalTangentTest/NormalTangentTest.glb");
    GltfLoadOptions fragmentBlinnPhong;
    fragmentBlinnPhong.decodeNormalTextures = false;
    fragmentBlinnPhong.decodeMetallicRoughness = false;
    GltfScene lean = loadGltf(path, fragmentBlinnPhong), full = loadGltf(path);
    const GltfMaterial &l = lean.materials[0], &f = full.materials[0];
    EXPECT_FALSE(l.normal.image);
    ASSERT_TRUE(l.baseColor.image);
    EXPECT_EQ(l.baseColor.image->pixels, f.baseColor.image->pixels);
    EXPECT_EQ(l.metallic, 1.0f); // the factors alone: nothing averaged the texture in
    EXPECT_FALSE(l.metallicRoughness.image);
    // twin: the default options decode the normal map and the metallic-roughness texture (per texel)
    ASSERT_TRUE(f.normal.image);
    EXPECT_EQ(f.normal.image->width, 2048);
    ASSERT_TRUE(f.metallicRoughness.image);
    EXPECT_EQ(f.metallicRoughness.image->width, 2048);
    EXPECT_EQ(f.metallic, 1.0f); // per texel: the factor stays the factor
    // the old rule (--metallic-roughness averaged) folds the texture's mean into the factor
    GltfLoadOptions averaged;
    averaged.perTexelMetallicRoughness = false;
    EXPECT_LT(loadGltf(path, averaged).materials[0].metallic, 1.0f);
}

TEST(GltfLoader, MirrorTestKeepsSuppliedTangentsExactlyWithBothHandednesses) {
    const fs::path path = test::sharedAsset("NormalTangentMirrorTest/NormalTangentMirrorTest.glb");
    GltfScene scene = loadGltf(path);
    const Mesh& mesh = onlyMesh(scene);
    EXPECT_EQ(scene.primitives[0].tangents, TangentSource::Supplied);
    EXPECT_EQ(scene.primitives[0].splitVertices, 0u);
    const std::vector<float> raw = rawGlbAttribute(path, "TANGENT", 4);
    ASSERT_EQ(mesh.vertices.size(), raw.size() / 4); // supplied: no vertex added or moved
    std::size_t negative = 0;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        glm::vec4 file(raw[4 * i], raw[4 * i + 1], raw[4 * i + 2], raw[4 * i + 3]);
        glm::vec3 unit = glm::normalize(glm::vec3(file));
        ASSERT_NEAR(glm::length(glm::vec3(mesh.vertices[i].tangent) - unit), 0.0f, 1e-6f) << "vertex " << i;
        ASSERT_EQ(mesh.vertices[i].tangent.w, file.w) << "vertex " << i;
        negative += file.w < 0.0f;
    }
    RecordProperty("supplied_w_negative", std::to_string(negative));
    RecordProperty("vertices", std::to_string(mesh.vertices.size()));
    std::printf("NormalTangentMirrorTest: %zu of %zu supplied tangents have w = -1\n", negative, mesh.vertices.size());
    EXPECT_EQ(negative, 80u); // measured: the mirrored test blocks; the other 2690 are right-handed
}

// Our tangents against the file's, vertex by vertex. The builder may split a vertex, so vertices are
// matched by what does not change under a split: position, uv and normal.
struct Agreement {
    std::size_t matched = 0, unmatched = 0, signAgree = 0;
    double meanAngleDegrees = 0.0, maxAngleDegrees = 0.0;
};

using VertexKey = std::tuple<float, float, float, float, float, float, float, float>;
VertexKey keyOf(const Vertex& v) {
    return {v.position.x, v.position.y, v.position.z, v.uv.x, v.uv.y, v.normal.x, v.normal.y, v.normal.z};
}

Agreement compareTangents(const Mesh& supplied, const Mesh& ours) {
    std::multimap<VertexKey, glm::vec4> byKey;
    for (const Vertex& v : supplied.vertices) byKey.emplace(keyOf(v), v.tangent);
    Agreement a;
    double angleSum = 0.0;
    for (const Vertex& v : ours.vertices) {
        auto [lo, hi] = byKey.equal_range(keyOf(v));
        if (lo == hi) {
            ++a.unmatched;
            continue;
        }
        // Coincident vertices in the file (a seam with equal uv and normal) may carry different frames:
        // take the closest, so that a split is compared with the copy it corresponds to.
        double best = 1e9;
        bool sign = false;
        for (auto it = lo; it != hi; ++it) {
            float c = glm::clamp(glm::dot(glm::vec3(v.tangent), glm::vec3(it->second)), -1.0f, 1.0f);
            double angle = glm::degrees(std::acos(double(c)));
            bool agrees = v.tangent.w == it->second.w;
            if (angle - (agrees ? 1e-3 : 0.0) < best) best = angle, sign = agrees;
        }
        ++a.matched;
        angleSum += best;
        a.maxAngleDegrees = std::max(a.maxAngleDegrees, best);
        a.signAgree += sign;
    }
    a.meanAngleDegrees = a.matched ? angleSum / double(a.matched) : 0.0;
    return a;
}

TEST(GltfLoader, RegeneratedTangentsAgreeWithTheMirrorTestsSuppliedOnes) {
    const fs::path path = test::sharedAsset("NormalTangentMirrorTest/NormalTangentMirrorTest.glb");
    GltfLoadOptions regenerate;
    regenerate.regenerateTangents = true;
    regenerate.decodeTextures = false;
    GltfScene supplied = loadGltf(path), ours = loadGltf(path, regenerate);
    ASSERT_EQ(ours.primitives.at(0).tangents, TangentSource::Generated);
    const Mesh& mesh = onlyMesh(ours);
    Agreement a = compareTangents(onlyMesh(supplied), mesh);
    const double signRate = double(a.signAgree) / double(a.matched);
    RecordProperty("mean_angle_deg", std::to_string(a.meanAngleDegrees));
    RecordProperty("max_angle_deg", std::to_string(a.maxAngleDegrees));
    RecordProperty("sign_agreement", std::to_string(signRate));
    RecordProperty("split_vertices", std::to_string(ours.primitives[0].splitVertices));
    std::printf("regenerated vs supplied: %zu matched, %zu unmatched, mean %.3f deg, max %.3f deg, "
                "sign agreement %.4f, %zu split vertices\n",
                a.matched, a.unmatched, a.meanAngleDegrees, a.maxAngleDegrees, signRate,
                ours.primitives[0].splitVertices);
    EXPECT_EQ(a.matched, 2770u); // every vertex compared: the rates below are not of an empty set
    EXPECT_EQ(a.unmatched, 0u);
    EXPECT_EQ(mesh.vertices.size(), onlyMesh(supplied).vertices.size() + ours.primitives[0].splitVertices);
    EXPECT_LT(a.meanAngleDegrees, kMeanAngleBound);
    EXPECT_LT(a.maxAngleDegrees, kMaxAngleBound);
    EXPECT_GE(signRate, kSignRateBound);

    // Must-fail twin: the same builder with the lecture's OpenGL uv origin (bitangent = +dP/dv) on glTF uv.
    // T is unchanged, but every handedness flips: the agreement that the test above relies on collapses.
    Mesh wrong = mesh;
    buildMikkTSpaceFrames(wrong, {.uvOrigin = UvOrigin::BottomLeft});
    Agreement twin = compareTangents(onlyMesh(supplied), wrong);
    EXPECT_EQ(twin.matched, 2770u);
    const double twinRate = double(twin.signAgree) / double(twin.matched);
    RecordProperty("twin_sign_agreement", std::to_string(twinRate));
    std::printf("must-fail twin (OpenGL uv origin): mean %.3f deg, sign agreement %.4f\n", twin.meanAngleDegrees,
                twinRate);
    EXPECT_LT(twinRate, 1.0 - kSignRateBound);
}

} // namespace
} // namespace wrinkle::io
