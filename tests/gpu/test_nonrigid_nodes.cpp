// Slide "Space Transforms" under transforms model space cannot light: a normal-mapped sphere placed by a
// node with non-uniform scale, shear or a mirroring scale, against the same surface with the transform baked
// into its vertices by the test (identity node). The exact path (primitives moved to world space at load)
// must match it; the twin draws the lecture's model-space path (--node-lighting model-space), which is off.
#include <cmath>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "request/render_request.h"
#include "compare/metrics.h"
#include "core/procedural.h"
#include "core/procedural_textures.h"
#include "core/spaces.h"
#include "gpu/gpu_fixture.h"
#include "io/image_io.h"
#include "support/gltf_builder.h"
#include "support/test_env.h"

namespace wrinkle::test {
namespace {

constexpr int kSize = 128;
using Json = GltfBuilder::Json;

// The sphere with its normal map; `bake`: positions, normals, tangents moved by `model` here, node identity.
std::filesystem::path sphereFile(const std::filesystem::path& dir, const std::string& name, const glm::mat4& model,
                                 bool bake) {
    Mesh sphere = makeUvSphere(96, 48);
    const glm::mat3 normals = normalMatrix(model);
    const float reflection = reflectionSign(model);
    std::vector<float> p, n, uv, t;
    for (const Vertex& v : sphere.vertices) {
        glm::vec3 pos = bake ? transformPoint(model, v.position) : v.position;
        glm::vec3 nor = bake ? glm::normalize(normals * v.normal) : v.normal;
        glm::vec4 tan = bake ? glm::vec4(glm::normalize(glm::mat3(model) * glm::vec3(v.tangent)), v.tangent.w * reflection)
                             : v.tangent;
        p.insert(p.end(), {pos.x, pos.y, pos.z});
        n.insert(n.end(), {nor.x, nor.y, nor.z});
        uv.insert(uv.end(), {v.uv.x, v.uv.y});
        t.insert(t.end(), {tan.x, tan.y, tan.z, tan.w});
    }
    std::vector<std::uint32_t> indices = sphere.indices;
    if (bake && reflection < 0.0f)
        for (std::size_t i = 0; i < indices.size(); i += 3) std::swap(indices[i + 1], indices[i + 2]);
    GltfBuilder b;
    Json attributes = {{"POSITION", b.floats(p, "VEC3")}, {"NORMAL", b.floats(n, "VEC3")},
                       {"TEXCOORD_0", b.floats(uv, "VEC2")}, {"TANGENT", b.floats(t, "VEC4")}};
    Json primitive = GltfBuilder::primitive(attributes, b.add(indices, 5125, "SCALAR"));
    primitive["material"] = 0;
    b.mesh({primitive});
    Json node = {{"mesh", 0}};
    if (!bake) {
        std::vector<float> m(16);
        for (int i = 0; i < 16; ++i) m[std::size_t(i)] = model[i / 4][i % 4];
        node["matrix"] = m;
    }
    b.scene({b.node(node)});
    io::writeImage(dir / "rivets.png", makePatternNormalMap(Pattern::Rivets, 128, 6.0f));
    b.doc()["images"] = Json::array({Json{{"uri", "rivets.png"}}});
    b.doc()["textures"] = Json::array({Json{{"source", 0}}});
    b.doc()["materials"] = Json::array({Json{{"normalTexture", {{"index", 0}}},
                                             {"pbrMetallicRoughness",
                                              {{"baseColorFactor", {0.7, 0.5, 0.3, 1.0}},
                                               {"metallicFactor", 0.0},
                                               {"roughnessFactor", 0.35}}}}});
    return b.write(dir, name);
}

} // namespace

class NonRigidNodes : public GpuTest {
  protected:
    Image8 draw(const std::filesystem::path& file, const std::string& mode, const std::string& nodeLighting) {
        std::vector<std::string> argv = {"--scene", file.string(), "--mode", mode, "--size",
                                         std::to_string(kSize) + "x" + std::to_string(kSize), "--eye", "0.5,0.8,4.2",
                                         "--target", "0,0,0", "--light", "2,3,3", "--node-lighting", nodeLighting};
        request::Args args(argv, request::renderSwitchNames(), request::renderOptionNames());
        request::RenderRequest request = request::parseRenderRequest(args);
        return render(request.scene, request.settings, kSize, kSize);
    }

    compare::Metrics versusBaked(const std::string& name, const glm::mat4& model, const std::string& mode,
                                 const std::string& nodeLighting) {
        // One folder per lighting path: the exact test and its twin run in parallel under ctest -j.
        auto dir = outputDir("NonRigidNodes-" + name + "-" + nodeLighting);
        Image8 baked = draw(sphereFile(dir, "baked", model, true), mode, "exact");
        Image8 noded = draw(sphereFile(dir, "node", model, false), mode, nodeLighting);
        io::writeImage(dir / "baked.png", baked);
        io::writeImage(dir / ("node-" + nodeLighting + ".png"), noded);
        auto m = compare::compareImages(baked, noded, compare::interiorMask(baked, noded, 1));
        std::printf("%s, %s, %s: %s\n", name.c_str(), mode.c_str(), nodeLighting.c_str(), compare::describe(m).c_str());
        return m;
    }
};

glm::mat4 stretched() { // the case: scale (1.8, 0.6, 1) and a rotation
    return glm::rotate(glm::mat4(1.0f), 0.6f, glm::normalize(glm::vec3(0.3f, 1.0f, 0.2f))) *
           glm::scale(glm::mat4(1.0f), glm::vec3(1.8f, 0.6f, 1.0f));
}
glm::mat4 sheared() {
    glm::mat4 shear(1.0f);
    shear[1][0] = 0.5f; // x += 0.5 y
    shear[2][1] = -0.3f;
    return glm::rotate(glm::mat4(1.0f), -0.4f, glm::vec3(0, 1, 0)) * shear;
}
glm::mat4 mirroredStretch() { return glm::scale(glm::mat4(1.0f), glm::vec3(-1.4f, 0.7f, 1.0f)); }

TEST_F(NonRigidNodes, ExactPathMatchesTheSurfaceBakedByTheTest) {
    for (const char* mode : {"normalmap-tangent", "fragment", "vertex"}) {
        for (auto [name, model] : {std::pair{"stretched", stretched()}, std::pair{"sheared", sheared()},
                                   std::pair{"mirrored", mirroredStretch()}}) {
            auto m = versusBaked(name, model, mode, "exact");
            // Measured 0 mean, max 0: the same floats in both vertex buffers up to rounding.
            EXPECT_LE(m.meanAbs, 0.1) << name << " " << mode << ": " << compare::describe(m);
            EXPECT_GT(m.pixels, kSize * kSize / 8) << name;
        }
    }
}

TEST_F(NonRigidNodes, MustFailTwinModelSpaceLightingIsOff) {
    for (auto [name, model] : {std::pair{"stretched", stretched()}, std::pair{"sheared", sheared()}}) {
        auto m = versusBaked(name, model, "normalmap-tangent", "model-space");
        EXPECT_GT(m.meanAbs, 0.1) << name << ": " << compare::describe(m);
        EXPECT_GT(m.meanAbs, 2.0) << name << ": " << compare::describe(m);
    }
}

} // namespace wrinkle::test
