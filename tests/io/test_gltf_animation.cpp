// io::loadGltf posing files (glTF 2.0 §3.7.3.3 skins, §3.7.2.2 morph targets, §3.11 animations) written by
// the test: a two-bone strip bent 90 degrees whose vertices, normals and tangents are worked out by hand, a
// morph target at weights 0, 0.5 and 1 against the blend the test builds, and each interpolation mode read
// from a file; each with a twin that runs the loader the wrong way. The Khronos Fox at several times.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "io/gltf/loader.h"
#include "io/gltf/pose.h"
#include "support/gltf_builder.h"
#include "support/gltf_rig_files.h"
#include "support/test_env.h"

namespace wrinkle::io {
namespace {

using test::GltfBuilder;
using Json = GltfBuilder::Json;

float distance(glm::vec3 a, glm::vec3 b) { return glm::length(a - b); }

GltfScene loadBent(const std::filesystem::path& file, float time, bool deformTangents = true) {
    GltfLoadOptions options;
    options.animation = "bend";
    options.time = time;
    options.deformTangents = deformTangents;
    return loadGltf(file, options);
}

// The strip's far half (x > 1) hangs on bone 1 at (1, 0, 0); bent by `degrees` about +y, a point there
// goes to (1, y, 0) + R (x - 1, 0, 0), R taking +x to (cos, 0, -sin) and +z to (sin, 0, cos).
TEST(GltfAnimation, TwoBoneSkinBendsAsWorkedOutByHand) {
    auto file = test::writeTwoBoneStrip(test::outputDir("GltfAnimation_skin"), "strip");
    for (float degrees : {0.0f, 45.0f, 90.0f}) {
        SCOPED_TRACE(degrees);
        GltfScene scene = loadBent(file, degrees / 90.0f);
        ASSERT_EQ(scene.draws.size(), 1u);
        const GltfDraw& draw = scene.draws[0];
        ASSERT_TRUE(draw.posed);
        EXPECT_EQ(draw.model, glm::mat4(1.0f)); // skinned: world space; the mesh node's (5, 0, 0) is ignored
        const float c = std::cos(glm::radians(degrees)), s = std::sin(glm::radians(degrees));
        const glm::vec3 farNormal(s, 0, c), farTangent(c, 0, -s);
        int far = 0, seam = 0;
        for (const Vertex& v : draw.posed->vertices) {
            glm::vec3 rest = v.position;
            if (v.uv.x * 2.0f > 1.0f + 1e-4f) { // on bone 1 alone
                float along = v.uv.x * 2.0f - 1.0f;
                EXPECT_LT(distance(v.position, glm::vec3(1 + along * c, rest.y, -along * s)), 1e-5f);
                EXPECT_LT(distance(v.normal, farNormal), 1e-5f);
                EXPECT_LT(distance(glm::vec3(v.tangent), farTangent), 1e-5f);
                ++far;
            } else if (std::abs(v.uv.x * 2.0f - 1.0f) < 1e-4f) { // the seam: half on each bone
                // M = (I + R) / 2 keeps the point (it lies on the joint); its M^-T takes +z to the bisector.
                EXPECT_LT(distance(v.position, glm::vec3(1, rest.y, 0)), 1e-5f);
                EXPECT_LT(distance(v.normal, glm::normalize(glm::vec3(0, 0, 1) + farNormal)), 1e-5f);
                ++seam;
            } else {
                EXPECT_LT(distance(v.normal, glm::vec3(0, 0, 1)), 1e-6f);
                EXPECT_LT(distance(glm::vec3(v.tangent), glm::vec3(1, 0, 0)), 1e-6f);
            }
            EXPECT_EQ(v.tangent.w, 1.0f);
        }
        EXPECT_EQ(far, 4);  // columns x = 1.5 and 2, two rows
        EXPECT_EQ(seam, 2); // x = 1
        EXPECT_LT(distance(scene.boundsMax, glm::vec3(1 + c, 0.5f, 0.0f)), 1e-5f); // the far end's x, then 1
    }
}

// The twin: tangents left in the bind pose while normals move (the classic bug) — at 90 degrees the far
// half's tangent then lies along its normal.
TEST(GltfAnimation, TangentsLeftInTheBindPoseAreWrongWhenBent) {
    auto file = test::writeTwoBoneStrip(test::outputDir("GltfAnimation_skin_twin"), "strip");
    GltfScene scene = loadBent(file, 1.0f, false);
    int wrong = 0;
    for (const Vertex& v : scene.draws[0].posed->vertices)
        if (v.uv.x * 2.0f > 1.0f + 1e-4f) {
            EXPECT_LT(distance(glm::vec3(v.tangent), glm::vec3(1, 0, 0)), 1e-6f);
            EXPECT_NEAR(std::abs(glm::dot(glm::vec3(v.tangent), v.normal)), 1.0f, 1e-5f);
            ++wrong;
        }
    EXPECT_EQ(wrong, 4);
}

TEST(GltfAnimation, RestPoseWithoutAnAnimationIsTheBindPose) {
    auto file = test::writeTwoBoneStrip(test::outputDir("GltfAnimation_rest"), "strip");
    GltfScene scene = loadGltf(file);
    EXPECT_EQ(scene.animation, -1);
    for (const Vertex& v : scene.draws[0].posed->vertices) EXPECT_LT(distance(v.normal, glm::vec3(0, 0, 1)), 1e-6f);
    EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
    GltfLoadOptions byIndex;
    byIndex.animation = "0";
    byIndex.time = 1.0f;
    EXPECT_EQ(loadGltf(file, byIndex).animation, 0);
}

TEST(GltfAnimation, UnknownAnimationNamesTheFileAndItsAnimations) {
    auto file = test::writeTwoBoneStrip(test::outputDir("GltfAnimation_unknown"), "strip");
    GltfLoadOptions options;
    options.animation = "walk";
    std::string error = test::errorOf([&] { loadGltf(file, options); });
    EXPECT_NE(error.find("strip.gltf: no animation 'walk'; it has 0 'bend'"), std::string::npos) << error;
    options.animation = "3";
    EXPECT_NE(test::errorOf([&] { loadGltf(file, options); }).find("no animation '3'"), std::string::npos);
}

// A quad whose target 0 lifts vertex 2 by (0, 0, 1) and tilts its normal: base + w * target, normal
// renormalised, at the mesh's weights and at an animation's STEP weights.
TEST(GltfAnimation, MorphTargetBlendsAsTheTestBuildsIt) {
    auto dir = test::outputDir("GltfAnimation_morph");
    for (float w : {0.0f, 0.5f, 1.0f}) {
        SCOPED_TRACE(w);
        GltfScene scene = loadGltf(test::writeMorphQuad(dir, "morph" + std::to_string(int(w * 10)), w));
        const Mesh& posed = *scene.draws[0].posed;
        const Mesh& base = *scene.primitives[0].mesh;
        ASSERT_EQ(posed.vertices.size(), base.vertices.size());
        for (std::size_t i = 0; i < posed.vertices.size(); ++i) {
            const bool lifted = base.vertices[i].position == glm::vec3(1, 1, 0);
            glm::vec3 expected = base.vertices[i].position + (lifted ? w * glm::vec3(0, 0, 1) : glm::vec3(0.0f));
            EXPECT_EQ(posed.vertices[i].position, expected);
            glm::vec3 normal = glm::normalize(glm::vec3(0, 0, 1) + (lifted ? w * glm::vec3(1, 0, 0) : glm::vec3(0.0f)));
            EXPECT_LT(distance(posed.vertices[i].normal, normal), 1e-6f);
            EXPECT_NEAR(glm::dot(glm::vec3(posed.vertices[i].tangent), posed.vertices[i].normal), 0.0f, 1e-6f);
        }
    }
    // The animation's weights (STEP: 0.25 until t = 1, then 1) replace the mesh's.
    auto file = test::writeMorphQuad(dir, "morph_animated", 0.0f, true);
    for (auto [time, w] : {std::pair{0.5f, 0.25f}, std::pair{1.5f, 1.0f}}) {
        GltfLoadOptions options;
        options.time = time;
        GltfScene scene = loadGltf(file, options);
        float z = 0.0f;
        for (const Vertex& v : scene.draws[0].posed->vertices) z = std::max(z, v.position.z);
        EXPECT_FLOAT_EQ(z, w);
    }
}

// One node per interpolation (and a camera and a light on the LINEAR one), translation x keyed 0 at t = 1 and 4 at t = 3 (CUBICSPLINE: out-tangent 3
// at the first key, in-tangent 0 at the second). Hand values: STEP holds 0 until 3; LINEAR 2 at t = 2;
// Hermite at u = 1/2 with dt = 2: (1/2) 0 + (1/8) 2*3 + (1/2) 4 - (1/8) 2*0 = 2.75; before t = 1 and after
// t = 3 the end values hold.
TEST(GltfAnimation, EachInterpolationFromTheFileMatchesHandValues) {
    auto file = test::writeInterpolations(test::outputDir("GltfAnimation_interpolation"), "modes");
    struct Sample { float time, step, linear, cubic; };
    for (Sample s : {Sample{0.0f, 0, 0, 0}, Sample{2.0f, 0, 2, 2.75f}, Sample{2.999f, 0, 3.998f, 3.99999f},
                     Sample{5.0f, 4, 4, 4}}) {
        SCOPED_TRACE(s.time);
        GltfLoadOptions options;
        options.time = s.time;
        GltfScene scene = loadGltf(file, options);
        ASSERT_EQ(scene.draws.size(), 3u);
        EXPECT_NEAR(scene.draws[0].model[3].x, s.step, 1e-4f);
        EXPECT_NEAR(scene.draws[1].model[3].x, s.linear, 1e-3f);
        EXPECT_NEAR(scene.draws[2].model[3].x, s.cubic, 1e-3f);
        ASSERT_EQ(scene.cameras.size(), 1u);
        EXPECT_NEAR(scene.cameras[0].eye.x, s.linear, 1e-3f); // the camera rides its animated node
        ASSERT_EQ(scene.lights.size(), 1u);
        EXPECT_NEAR(scene.lights[0].position.x, s.linear, 1e-3f); // so does the light
    }
}

// A broken animation costs itself, not the model: loading warns and draws the rest pose; asking for it
// is refused in one line naming the file and the fault.
TEST(GltfAnimation, BrokenAnimationWarnsAndIsRefusedWhenAskedFor) {
    auto dir = test::outputDir("GltfAnimation_broken");
    const std::vector<std::pair<std::function<void(Json&)>, std::string>> faults = {
        {[](Json& d) { d["animations"][0]["samplers"][0]["interpolation"] = "BOUNCE"; },
         "animation 0 sampler 0: unknown interpolation 'BOUNCE'"},
        {[](Json& d) { d["animations"][0]["channels"][0]["target"]["node"] = 42; },
         "animation 0 channel 0: node 42 does not exist"},
        {[](Json& d) { d["animations"][0]["channels"][0]["target"]["path"] = "rotation"; }, // VEC3 for a quaternion
         "animation 0 channel 0: its sampler gives 3 values per keyframe, rotation needs 4"},
    };
    int n = 0;
    for (const auto& [breakIt, reason] : faults) {
        SCOPED_TRACE(reason);
        GltfBuilder b = test::interpolationBuilder();
        breakIt(b.doc());
        auto file = b.write(dir, "broken" + std::to_string(n++));
        GltfScene scene = loadGltf(file);
        ASSERT_EQ(scene.warnings.size(), 1u);
        EXPECT_EQ(scene.warnings[0], reason + "; that animation cannot be played");
        EXPECT_EQ(scene.animation, -1);
        GltfLoadOptions options;
        options.time = 2.0f;
        std::string error = test::errorOf([&] { loadGltf(file, options); });
        EXPECT_EQ(error, file.string() + ": animation 0 cannot be played: " + reason);
    }
    // The twin: the unbroken file poses at that time.
    GltfLoadOptions options;
    options.time = 2.0f;
    EXPECT_EQ(loadGltf(test::writeInterpolations(dir, "whole"), options).animation, 0);
}

// The Khronos Fox (one skin, 24 joints; Survey, Walk, Run): every animation poses at several times, the
// posed mesh stays the fox's size (a skin without its inverse bind matrices, or joints composed in the
// wrong order, scatters it by its own height or more), and the same time poses the same mesh twice.
TEST(GltfAnimation, KhronosFoxPosesEachAnimationAtSeveralTimes) {
    const auto fox = test::sharedAsset("Khronos_Fox/Fox.gltf");
    GltfScene rest = loadGltf(fox);
    ASSERT_EQ(rest.rig->animations.size(), 3u);
    const glm::vec3 restSize = rest.boundsMax - rest.boundsMin;
    const float restDiagonal = glm::length(restSize);
    float smallest = 1e9f, largest = 0.0f;
    for (const char* name : {"Survey", "Walk", "Run"}) {
        for (float time : {0.0f, 0.4f, 0.9f}) {
            SCOPED_TRACE(std::string(name) + " " + std::to_string(time));
            GltfLoadOptions options;
            options.animation = name;
            options.time = time;
            GltfScene posed = loadGltf(fox, options);
            EXPECT_TRUE(posed.warnings.empty()) << posed.warnings.front();
            glm::vec3 size = posed.boundsMax - posed.boundsMin;
            smallest = std::min(smallest, glm::length(size) / restDiagonal);
            largest = std::max(largest, glm::length(size) / restDiagonal);
            // Measured: the diagonal stays within 0.94..1.05 of the rest pose's over these poses.
            EXPECT_GT(glm::length(size), 0.85f * restDiagonal);
            EXPECT_LT(glm::length(size), 1.15f * restDiagonal);
            GltfScene again = loadGltf(fox, options);
            EXPECT_EQ(0, std::memcmp(again.draws[0].posed->vertices.data(), posed.draws[0].posed->vertices.data(),
                                     posed.draws[0].posed->vertices.size() * sizeof(Vertex)));
        }
    }
    RecordProperty("diagonal_ratio", std::to_string(smallest) + " .. " + std::to_string(largest));
}

} // namespace
} // namespace wrinkle::io
