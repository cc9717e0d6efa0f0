// glTF 2.0 animation sampling (spec §3.11 "Animations", Appendix C "Animation sampler interpolation
// modes"): keyframes interpolated STEP, LINEAR (spherical for rotations) or CUBICSPLINE (cubic Hermite with
// the keyframe's in/out tangents scaled by the interval), clamped to the first and last keyframe outside
// their range; and node poses (translation, rotation, scale, morph weights) from a set of channels.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace wrinkle {

enum class Interpolation { Step, Linear, CubicSpline };
enum class AnimatedPath { Translation, Rotation, Scale, Weights };

struct AnimationSampler {
    std::vector<float> times;  // strictly increasing keyframe times, seconds
    std::vector<float> values; // per keyframe `components` numbers; CUBICSPLINE: in-tangent, value, out-tangent
    int components = 3;        // 3 translation/scale, 4 rotation (x, y, z, w), N morph weights
    Interpolation interpolation = Interpolation::Linear;
};

// The sampler's value at `time`. Rotations (quaternions x, y, z, w) come back unit length; LINEAR rotations
// take the shorter arc (q and -q are the same rotation). Throws Error on an inconsistent sampler.
std::vector<float> sampleAnimation(const AnimationSampler& sampler, float time, bool rotation);

struct AnimationChannel {
    int node = -1;
    AnimatedPath path = AnimatedPath::Translation;
    int sampler = -1;
};

struct Animation {
    std::string name;
    std::vector<AnimationSampler> samplers;
    std::vector<AnimationChannel> channels;
    float duration() const; // the last keyframe time over all samplers
};

// A node's local transform as glTF gives it: TRS (applied T * R * S), or a matrix that no channel animates.
struct NodePose {
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f}; // glm order (w, x, y, z)
    glm::vec3 scale{1.0f};
    std::optional<glm::mat4> matrix;           // set: the node's fixed matrix (glTF forbids animating it)
    std::vector<float> weights;                // morph target weights of the node's mesh

    glm::mat4 local() const;
};

// `poses` (one per node, the file's rest values) with every channel of `animation` applied at `time`.
std::vector<NodePose> poseAt(const std::vector<NodePose>& rest, const Animation& animation, float time);

} // namespace wrinkle
