// glTF animation sampling (§3.11, Appendix C) against values worked out by hand, skins bending a bone 90°
// against the analytic pose, a mirrored and a non-uniformly scaled skin against geometry, and morph targets
// against the blend built here. Each has a twin through the real code run the wrong way.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/animation.h"
#include "core/error.h"
#include "core/skinning.h"

namespace wrinkle {
namespace {

AnimationSampler sampler(std::vector<float> times, std::vector<float> values, int components, Interpolation i) {
    return {std::move(times), std::move(values), components, i};
}

float angleAboutY(const std::vector<float>& q) { return 2.0f * std::atan2(q[1], q[3]); }

} // namespace

TEST(Animation, StepAndLinearAtChosenTimesIncludingOutsideTheKeyframes) {
    auto s = sampler({1.0f, 2.0f, 4.0f}, {0, 0, 0, 10, 20, 30, 30, 20, 10}, 3, Interpolation::Linear);
    EXPECT_EQ(sampleAnimation(s, 0.0f, false), (std::vector<float>{0, 0, 0})) << "before the first keyframe";
    EXPECT_EQ(sampleAnimation(s, 1.5f, false), (std::vector<float>{5, 10, 15}));
    EXPECT_EQ(sampleAnimation(s, 3.0f, false), (std::vector<float>{20, 20, 20})); // half way from key 1 to 2
    EXPECT_EQ(sampleAnimation(s, 9.0f, false), (std::vector<float>{30, 20, 10})) << "after the last keyframe";
    s.interpolation = Interpolation::Step; // the twin and its own case: held until the next keyframe
    EXPECT_EQ(sampleAnimation(s, 1.99f, false), (std::vector<float>{0, 0, 0}));
    EXPECT_EQ(sampleAnimation(s, 2.0f, false), (std::vector<float>{10, 20, 30}));
    EXPECT_EQ(sampleAnimation(s, 3.9f, false), (std::vector<float>{10, 20, 30}));
}

TEST(Animation, LinearRotationsSlerpAlongTheShorterArc) {
    const float h = std::sqrt(0.5f); // 0 and 90 degrees about +Y, the second given as -q (the same rotation)
    auto s = sampler({0.0f, 1.0f}, {0, 0, 0, 1, 0, -h, 0, -h}, 4, Interpolation::Linear);
    std::vector<float> q = sampleAnimation(s, 0.25f, true);
    EXPECT_NEAR(angleAboutY(q), glm::radians(22.5f), 1e-5f) << "not a quarter of the way along the short arc";
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0f, 1e-6f);
    // The twin: the same keys interpolated as plain numbers (not as a rotation) go the long way round.
    std::vector<float> lerped = sampleAnimation(s, 0.25f, false);
    EXPECT_GT(std::abs(angleAboutY(lerped) - glm::radians(22.5f)), glm::radians(5.0f));
}

TEST(Animation, CubicSplineReproducesACubicAndScalesTangentsByTheInterval) {
    // f(t) = t^3 with keys at t = 0, 2, 4 (intervals of 2 s): tangents f'(t) = 3t^2 per second. Hermite with
    // m = dt * f' is exact for a cubic: f(1) = 1, f(3) = 27.
    std::vector<float> values;
    for (float t : {0.0f, 2.0f, 4.0f}) values.insert(values.end(), {3 * t * t, t * t * t, 3 * t * t});
    auto s = sampler({0.0f, 2.0f, 4.0f}, values, 1, Interpolation::CubicSpline);
    EXPECT_NEAR(sampleAnimation(s, 1.0f, false)[0], 1.0f, 1e-5f);
    EXPECT_NEAR(sampleAnimation(s, 3.0f, false)[0], 27.0f, 1e-4f);
    EXPECT_EQ(sampleAnimation(s, -1.0f, false)[0], 0.0f);
    EXPECT_EQ(sampleAnimation(s, 5.0f, false)[0], 64.0f);
    // The twin: the same keyframe values read as LINEAR miss the curve (f(1) = 4 on the chord).
    auto linear = sampler({0.0f, 2.0f, 4.0f}, {0.0f, 8.0f, 64.0f}, 1, Interpolation::Linear);
    EXPECT_NEAR(sampleAnimation(linear, 1.0f, false)[0], 4.0f, 1e-6f);
    EXPECT_THROW(sampleAnimation(sampler({0.0f, 2.0f}, {1, 2, 3}, 1, Interpolation::CubicSpline), 1.0f, false),
                 Error);
}

TEST(Animation, PoseAppliesChannelsToTheirNodesOnly) {
    Animation a;
    a.name = "walk";
    a.samplers.push_back(sampler({0.0f, 1.0f}, {0, 0, 0, 2, 0, 0}, 3, Interpolation::Linear));
    a.channels.push_back({1, AnimatedPath::Translation, 0});
    std::vector<NodePose> rest(2);
    rest[0].translation = {5, 5, 5};
    rest[1].matrix = glm::mat4(1.0f);
    auto posed = poseAt(rest, a, 0.5f);
    EXPECT_EQ(posed[0].translation, glm::vec3(5, 5, 5));
    EXPECT_EQ(posed[1].translation, glm::vec3(1, 0, 0));
    EXPECT_FALSE(posed[1].matrix.has_value()) << "an animated node is TRS";
    EXPECT_EQ(posed[1].local()[3], glm::vec4(1, 0, 0, 1));
    EXPECT_FLOAT_EQ(a.duration(), 1.0f);
    a.channels.push_back({7, AnimatedPath::Translation, 0});
    EXPECT_THROW(poseAt(rest, a, 0.5f), Error);
}

TEST(Skinning, TwoBonesBendingNinetyDegreesMatchTheAnalyticPose) {
    // A strip along +Y; bone 0 at the origin, bone 1 at y = 1 turned 90 degrees about +Z. A vertex at y = 1.5
    // on bone 1 alone goes to (-0.5, 1, 0); its normal +X to +Y; its tangent +Y to -X; w kept.
    Mesh bind;
    Vertex v;
    v.position = {0.0f, 1.5f, 0.0f};
    v.normal = {1.0f, 0.0f, 0.0f};
    v.tangent = {0.0f, 1.0f, 0.0f, -1.0f};
    bind.vertices = {v, v};
    bind.vertices[1].position = {0.0f, 0.5f, 0.0f}; // on bone 0 alone: stays
    SkinInfluences influences;
    influences.joints = {{1, 0, 0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0, 0, 0}};
    influences.weights = {{1, 0, 0, 0, 0, 0, 0, 0}, {1, 0, 0, 0, 0, 0, 0, 0}};
    glm::mat4 bone1World = glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)) *
                           glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 0, 1));
    glm::mat4 bone1InverseBind = glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0));
    std::vector<glm::mat4> joints = {glm::mat4(1.0f), bone1World * bone1InverseBind};
    Mesh posed = skinMesh(bind, influences, joints);
    const Vertex& p = posed.vertices[0];
    EXPECT_NEAR(glm::length(p.position - glm::vec3(-0.5f, 1.0f, 0.0f)), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(p.normal - glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(glm::vec3(p.tangent) - glm::vec3(-1, 0, 0)), 0.0f, 1e-6f);
    EXPECT_EQ(p.tangent.w, -1.0f);
    EXPECT_EQ(posed.vertices[1].position, bind.vertices[1].position);
    // Half on each bone: the blend of the two matrices.
    influences.weights[0] = {0.5f, 0.5f, 0, 0, 0, 0, 0, 0};
    influences.joints[0] = {0, 1, 0, 0, 0, 0, 0, 0};
    EXPECT_NEAR(glm::length(skinMesh(bind, influences, joints).vertices[0].position - glm::vec3(-0.25f, 1.25f, 0.0f)),
                0.0f, 1e-6f);
    // The twin: the bind pose (identity joints) leaves the frame where it was.
    Mesh unposed = skinMesh(bind, influences, {glm::mat4(1.0f), glm::mat4(1.0f)});
    EXPECT_GT(glm::length(glm::vec3(unposed.vertices[0].tangent) - glm::vec3(-1, 0, 0)), 1.0f);
    influences.joints[0][1] = 9;
    EXPECT_THROW(skinMesh(bind, influences, joints), Error);
}

TEST(Skinning, NormalsStayPerpendicularUnderNonUniformScaleAndMirrorsFlipHandedness) {
    // A slanted triangle; its skinned normal must be the face normal of the skinned triangle (computed here
    // from the posed positions: an independent oracle), and T must stay in the posed surface.
    Mesh bind;
    glm::vec3 a{0, 0, 0}, b{1, 0, 1}, c{0, 1, 1};
    glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    for (glm::vec3 p : {a, b, c}) {
        Vertex v;
        v.position = p;
        v.normal = n;
        v.tangent = glm::vec4(glm::normalize(b - a), 1.0f);
        bind.vertices.push_back(v);
    }
    bind.indices = {0, 1, 2};
    SkinInfluences influences;
    influences.joints.assign(3, {0, 0, 0, 0, 0, 0, 0, 0});
    influences.weights.assign(3, {1, 0, 0, 0, 0, 0, 0, 0});
    for (glm::vec3 scale : {glm::vec3(1.8f, 0.6f, 1.0f), glm::vec3(-1.0f, 1.0f, 1.0f)}) {
        glm::mat4 joint = glm::scale(glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(1, 2, 3)), scale);
        Mesh posed = skinMesh(bind, influences, {joint});
        const auto& v = posed.vertices;
        glm::vec3 face = glm::normalize(glm::cross(v[1].position - v[0].position, v[2].position - v[0].position));
        bool mirrored = glm::determinant(glm::mat3(joint)) < 0.0f;
        if (mirrored) face = -face; // a mirror reverses the winding, not the surface's outside
        EXPECT_NEAR(glm::length(v[0].normal - face), 0.0f, 1e-5f) << "scale " << scale.x;
        EXPECT_NEAR(glm::dot(glm::vec3(v[0].tangent), v[0].normal), 0.0f, 1e-6f);
        // The bitangent the glTF rule rebuilds must be the posed image of the bind bitangent.
        glm::vec3 bindBitangent = glm::cross(n, glm::vec3(bind.vertices[0].tangent)) * bind.vertices[0].tangent.w;
        glm::vec3 expected = glm::normalize(glm::mat3(joint) * bindBitangent);
        expected = glm::normalize(expected - glm::dot(expected, v[0].normal) * v[0].normal);
        glm::vec3 rebuilt = glm::cross(v[0].normal, glm::vec3(v[0].tangent)) * v[0].tangent.w;
        // (Under non-uniform scale M t and M b are no longer perpendicular, so only the side must agree.)
        EXPECT_GT(glm::dot(rebuilt, expected), mirrored ? 0.99f : 0.5f) << "scale " << scale.x << ": handedness lost";
        // The twin: the same vertex with w as the bind pose had it (not flipped) rebuilds the opposite
        // bitangent under the mirror.
        if (mirrored) {
            glm::vec3 unflipped = glm::cross(v[0].normal, glm::vec3(v[0].tangent)) * -v[0].tangent.w;
            EXPECT_LT(glm::dot(unflipped, expected), -0.99f);
        }
    }
}

TEST(Morphing, WeightsZeroHalfAndOneGiveTheBlendAndReorthonormaliseTheFrame) {
    Mesh base;
    Vertex v;
    v.position = {0, 0, 0};
    v.normal = {0, 0, 1};
    v.tangent = {1, 0, 0, 1};
    base.vertices = {v};
    MorphTarget target;
    target.positions = {{0, 0, 2}};
    target.normals = {{1, 0, -1}}; // at weight 1 the normal is +X
    target.tangents = {{-1, 1, 1}};
    for (float w : {0.0f, 0.5f, 1.0f}) {
        Mesh m = morphMesh(base, {target}, {w});
        glm::vec3 blendedNormal = glm::normalize(glm::vec3(w, 0, 1 - w));
        EXPECT_NEAR(glm::length(m.vertices[0].position - glm::vec3(0, 0, 2 * w)), 0.0f, 1e-6f) << w;
        EXPECT_NEAR(glm::length(m.vertices[0].normal - blendedNormal), 0.0f, 1e-6f) << w;
        EXPECT_NEAR(glm::dot(glm::vec3(m.vertices[0].tangent), m.vertices[0].normal), 0.0f, 1e-6f) << w;
        EXPECT_NEAR(glm::length(glm::vec3(m.vertices[0].tangent)), 1.0f, 1e-6f) << w;
        EXPECT_EQ(m.vertices[0].tangent.w, 1.0f);
    }
    EXPECT_THROW(morphMesh(base, {target}, {0.5f, 0.5f}), Error) << "two weights for one target";
}

} // namespace wrinkle
