// Animated glTF files for tests (glTF 2.0 §3.7.3.3 skins, §3.7.2.2 morph targets, §3.11 animations), built
// with GltfBuilder: a two-bone strip that an animation bends about +y, the same strip modelled bent, a quad
// with one morph target, and one node per interpolation mode. Header-only: the io and GPU suites use them.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "support/gltf_builder.h"

namespace wrinkle::test {

// The strip: x in {0, 0.5, 1, 1.5, 2} by y in {-0.5, 0.5} in the z = 0 plane facing +z, uv = (x / 2,
// 0.5 - y) (glTF's top-left origin), TANGENT (1, 0, 0, 1) supplied. Columns x <= 1 hang on bone 0 at the
// origin, x > 1 on bone 1 at (1, 0, 0), the column x = 1 half on each (`seamWeights`; false: on bone 0).
struct StripData {
    std::vector<float> positions, normals, uvs, tangents;
    std::vector<std::uint8_t> joints;
    std::vector<float> weights;
    std::vector<std::uint32_t> indices;
};

inline StripData stripData(bool seamWeights = true, int columns = 5) {
    StripData d;
    for (int c = 0; c < columns; ++c)
        for (int r = 0; r < 2; ++r) {
            float x = 2.0f * float(c) / float(columns - 1), y = r == 0 ? -0.5f : 0.5f;
            d.positions.insert(d.positions.end(), {x, y, 0});
            d.normals.insert(d.normals.end(), {0, 0, 1});
            d.uvs.insert(d.uvs.end(), {x / 2, 0.5f - y});
            d.tangents.insert(d.tangents.end(), {1, 0, 0, 1});
            d.joints.insert(d.joints.end(), {0, 1, 0, 0});
            float onBone1 = x > 1.0f + 1e-4f ? 1.0f : std::abs(x - 1.0f) < 1e-4f && seamWeights ? 0.5f : 0.0f;
            d.weights.insert(d.weights.end(), {1 - onBone1, onBone1, 0, 0});
        }
    for (std::uint32_t c = 0; c + 1 < std::uint32_t(columns); ++c) {
        std::uint32_t a = 2 * c, b = a + 1, e = a + 2, f = a + 3; // a (x, -y), b (x, +y), e, f the next column
        d.indices.insert(d.indices.end(), {a, e, f, a, f, b});
    }
    return d;
}

// The strip skinned to two bones; animation "bend" turns bone 1 about +y from 0 (t = 0) to 90 degrees
// (t = 1), LINEAR. The mesh node stands at (5, 0, 0), which a skinned mesh ignores (§3.7.3.3).
inline std::filesystem::path writeTwoBoneStrip(const std::filesystem::path& dir, const std::string& name,
                                               bool seamWeights = true, int columns = 5) {
    StripData d = stripData(seamWeights, columns);
    GltfBuilder b;
    using Json = GltfBuilder::Json;
    Json attributes = {{"POSITION", b.floats(d.positions, "VEC3")}, {"NORMAL", b.floats(d.normals, "VEC3")},
                       {"TEXCOORD_0", b.floats(d.uvs, "VEC2")},     {"TANGENT", b.floats(d.tangents, "VEC4")},
                       {"JOINTS_0", b.add(d.joints, 5121, "VEC4")}, {"WEIGHTS_0", b.floats(d.weights, "VEC4")}};
    b.mesh({GltfBuilder::primitive(attributes, b.add(d.indices, 5125, "SCALAR"))});
    b.node({{"mesh", 0}, {"skin", 0}, {"translation", {5, 0, 0}}});
    b.node({{"children", {2}}});
    b.node({{"translation", {1, 0, 0}}});
    std::vector<float> inverseBind = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,
                                      1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1};
    b.doc()["skins"] = Json::array({Json{{"joints", {1, 2}}, {"inverseBindMatrices", b.floats(inverseBind, "MAT4")}}});
    const float h = std::sqrt(0.5f);
    int times = b.floats({0, 1}, "SCALAR"), rotations = b.floats({0, 0, 0, 1, 0, h, 0, h}, "VEC4");
    b.doc()["animations"] = Json::array({Json{
        {"name", "bend"},
        {"samplers", Json::array({Json{{"input", times}, {"output", rotations}, {"interpolation", "LINEAR"}}})},
        {"channels", Json::array({Json{{"sampler", 0}, {"target", {{"node", 2}, {"path", "rotation"}}}}})}}});
    b.scene({0, 1});
    return b.write(dir, name);
}

// The same strip modelled bent by `degrees` (no skin): the far columns' positions, normals and tangents as
// bone 1 would place them, rigid weights (seamWeights false in the skinned file).
inline std::filesystem::path writeStripModelledBent(const std::filesystem::path& dir, const std::string& name,
                                                    float degrees, int columns = 5) {
    StripData d = stripData(false, columns);
    const float c = std::cos(degrees * 3.14159265358979f / 180.0f), s = std::sin(degrees * 3.14159265358979f / 180.0f);
    for (std::size_t v = 0; v < d.positions.size() / 3; ++v) {
        float x = d.positions[3 * v];
        if (!(x > 1.0f + 1e-4f)) continue;
        float along = x - 1.0f;
        d.positions[3 * v] = 1 + along * c, d.positions[3 * v + 2] = -along * s;
        d.normals[3 * v] = s, d.normals[3 * v + 2] = c;
        d.tangents[4 * v] = c, d.tangents[4 * v + 2] = -s;
    }
    GltfBuilder b;
    GltfBuilder::Json attributes = {{"POSITION", b.floats(d.positions, "VEC3")}, {"NORMAL", b.floats(d.normals, "VEC3")},
                                    {"TEXCOORD_0", b.floats(d.uvs, "VEC2")}, {"TANGENT", b.floats(d.tangents, "VEC4")}};
    b.mesh({GltfBuilder::primitive(attributes, b.add(d.indices, 5125, "SCALAR"))});
    b.node({{"mesh", 0}});
    b.scene({0});
    return b.write(dir, name);
}

// The unit quad with one morph target lifting vertex 2 (1, 1, 0) by (0, 0, 1), its normal displaced by
// (1, 0, 0); mesh weight `weight`. `animated`: an animation sets the weight STEP-wise, 0.25 from t = 0, 1 from t = 1.
inline std::filesystem::path writeMorphQuad(const std::filesystem::path& dir, const std::string& name, float weight,
                                            bool animated = false) {
    QuadData q;
    GltfBuilder b;
    using Json = GltfBuilder::Json;
    Json attributes = {{"POSITION", b.floats(q.positions, "VEC3")}, {"NORMAL", b.floats(q.normals, "VEC3")},
                       {"TEXCOORD_0", b.floats(q.uvs, "VEC2")}};
    Json primitive = GltfBuilder::primitive(attributes, b.add(q.indices, 5125, "SCALAR"));
    primitive["targets"] = Json::array({Json{{"POSITION", b.floats({0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0}, "VEC3")},
                                             {"NORMAL", b.floats({0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0}, "VEC3")}}});
    b.mesh({primitive});
    b.doc()["meshes"][0]["weights"] = {weight};
    b.node({{"mesh", 0}});
    if (animated) {
        int times = b.floats({0, 1}, "SCALAR"), weights = b.floats({0.25f, 1.0f}, "SCALAR");
        b.doc()["animations"] = Json::array({Json{
            {"samplers", Json::array({Json{{"input", times}, {"output", weights}, {"interpolation", "STEP"}}})},
            {"channels", Json::array({Json{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}})}}});
    }
    b.scene({0});
    return b.write(dir, name);
}

// Three nodes drawing the quad, each translated along x by one sampler: STEP, LINEAR, CUBICSPLINE, keyed
// x = 0 at t = 1 and x = 4 at t = 3 (the cubic's out-tangent at the first key 3, in-tangent at the second 0);
// the LINEAR node carries camera 0 and point light 0.
inline GltfBuilder interpolationBuilder() {
    QuadData q;
    GltfBuilder b;
    using Json = GltfBuilder::Json;
    b.mesh({GltfBuilder::primitive({{"POSITION", b.floats(q.positions, "VEC3")}, {"NORMAL", b.floats(q.normals, "VEC3")}},
                                   b.add(q.indices, 5125, "SCALAR"))});
    for (int n = 0; n < 3; ++n) b.node({{"mesh", 0}});
    b.doc()["nodes"][1]["camera"] = 0; // a camera on the LINEAR node follows it (§3.10: placed by its node)
    b.doc()["nodes"][1]["extensions"] = {{"KHR_lights_punctual", {{"light", 0}}}}; // and so does a light
    b.doc()["extensions"] = {{"KHR_lights_punctual", {{"lights", Json::array({Json{{"type", "point"}}})}}}};
    b.doc()["extensionsUsed"] = Json::array({"KHR_lights_punctual"});
    b.doc()["cameras"] = Json::array({Json{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}});
    int times = b.floats({1, 3}, "SCALAR");
    int linear = b.floats({0, 0, 0, 4, 0, 0}, "VEC3");
    int cubic = b.floats({0, 0, 0, 0, 0, 0, 3, 0, 0, /**/ 0, 0, 0, 4, 0, 0, 0, 0, 0}, "VEC3");
    Json samplers = Json::array({Json{{"input", times}, {"output", linear}, {"interpolation", "STEP"}},
                                 Json{{"input", times}, {"output", linear}, {"interpolation", "LINEAR"}},
                                 Json{{"input", times}, {"output", cubic}, {"interpolation", "CUBICSPLINE"}}});
    Json channels = Json::array();
    for (int n = 0; n < 3; ++n) channels.push_back(Json{{"sampler", n}, {"target", {{"node", n}, {"path", "translation"}}}});
    b.doc()["animations"] = Json::array({Json{{"samplers", samplers}, {"channels", channels}}});
    b.scene({0, 1, 2});
    return b;
}

inline std::filesystem::path writeInterpolations(const std::filesystem::path& dir, const std::string& name) {
    return interpolationBuilder().write(dir, name);
}

} // namespace wrinkle::test
