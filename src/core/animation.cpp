#include "core/animation.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace wrinkle {

namespace {
glm::quat toQuat(const float* v) { return glm::quat(v[3], v[0], v[1], v[2]); }

void fromQuat(const glm::quat& q, float* v) {
    v[0] = q.x, v[1] = q.y, v[2] = q.z, v[3] = q.w;
}

// The shorter-arc spherical interpolation (the glTF Sample Viewer's, and what a designer expects).
glm::quat slerpShorter(glm::quat a, glm::quat b, float t) {
    if (glm::dot(a, b) < 0.0f) b = -b;
    float cosine = glm::dot(a, b);
    if (cosine > 0.9995f) return glm::normalize(a + t * (b - a)); // nearly parallel: linear is exact enough
    float angle = std::acos(cosine);
    return (std::sin((1.0f - t) * angle) * a + std::sin(t * angle) * b) / std::sin(angle);
}

void checkSampler(const AnimationSampler& s) {
    const std::size_t keys = s.times.size();
    const std::size_t perKey = std::size_t(s.components) * (s.interpolation == Interpolation::CubicSpline ? 3 : 1);
    if (keys == 0 || s.components <= 0 || s.values.size() != keys * perKey)
        throw Error("animation sampler: " + std::to_string(keys) + " keyframes but " + std::to_string(s.values.size()) +
                    " values for " + std::to_string(s.components) + " components");
    for (std::size_t k = 1; k < keys; ++k)
        if (!(s.times[k] > s.times[k - 1])) throw Error("animation sampler: keyframe times do not increase");
}
} // namespace

std::vector<float> sampleAnimation(const AnimationSampler& s, float time, bool rotation) {
    checkSampler(s);
    const std::size_t n = std::size_t(s.components), keys = s.times.size();
    const bool cubic = s.interpolation == Interpolation::CubicSpline;
    const std::size_t stride = cubic ? 3 * n : n, valueOffset = cubic ? n : 0;
    auto value = [&](std::size_t k) { return s.values.data() + k * stride + valueOffset; };
    std::vector<float> out(n);
    // Outside the keyframes the first and last values hold (the spec's clamp).
    if (keys == 1 || time <= s.times.front()) {
        std::copy(value(0), value(0) + n, out.begin());
    } else if (time >= s.times.back()) {
        std::copy(value(keys - 1), value(keys - 1) + n, out.begin());
    } else {
        std::size_t k = std::size_t(std::upper_bound(s.times.begin(), s.times.end(), time) - s.times.begin()) - 1;
        const float t0 = s.times[k], t1 = s.times[k + 1], dt = t1 - t0, u = (time - t0) / dt;
        if (s.interpolation == Interpolation::Step) {
            std::copy(value(k), value(k) + n, out.begin());
        } else if (!cubic) {
            if (rotation && n == 4) fromQuat(slerpShorter(toQuat(value(k)), toQuat(value(k + 1)), u), out.data());
            else
                for (std::size_t c = 0; c < n; ++c) out[c] = value(k)[c] + u * (value(k + 1)[c] - value(k)[c]);
        } else { // Appendix C: Hermite with tangents m = dt * (out-tangent of k, in-tangent of k + 1)
            const float* outTangent = s.values.data() + k * stride + 2 * n;
            const float* inTangent = s.values.data() + (k + 1) * stride;
            const float u2 = u * u, u3 = u2 * u;
            const float h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
            for (std::size_t c = 0; c < n; ++c)
                out[c] = h00 * value(k)[c] + h10 * dt * outTangent[c] + h01 * value(k + 1)[c] + h11 * dt * inTangent[c];
        }
    }
    if (rotation && n == 4) fromQuat(glm::normalize(toQuat(out.data())), out.data());
    return out;
}

float Animation::duration() const {
    float last = 0.0f;
    for (const auto& s : samplers)
        if (!s.times.empty()) last = std::max(last, s.times.back());
    return last;
}

glm::mat4 NodePose::local() const {
    if (matrix) return *matrix;
    glm::mat4 m = glm::mat4_cast(rotation);
    m[0] *= scale.x, m[1] *= scale.y, m[2] *= scale.z;
    m[3] = glm::vec4(translation, 1.0f);
    return m;
}

std::vector<NodePose> poseAt(const std::vector<NodePose>& rest, const Animation& animation, float time) {
    std::vector<NodePose> poses = rest;
    for (const AnimationChannel& channel : animation.channels) {
        if (channel.node < 0 || std::size_t(channel.node) >= poses.size() || channel.sampler < 0 ||
            std::size_t(channel.sampler) >= animation.samplers.size())
            throw Error("animation '" + animation.name + "': a channel names a node or sampler that does not exist");
        NodePose& pose = poses[std::size_t(channel.node)];
        const AnimationSampler& sampler = animation.samplers[std::size_t(channel.sampler)];
        std::vector<float> v = sampleAnimation(sampler, time, channel.path == AnimatedPath::Rotation);
        auto need = [&](std::size_t count) {
            if (v.size() != count)
                throw Error("animation '" + animation.name + "': a channel's sampler has " + std::to_string(v.size()) +
                            " components, its path needs " + std::to_string(count));
        };
        if (channel.path == AnimatedPath::Weights) {
            pose.weights = std::move(v);
            continue;
        }
        need(channel.path == AnimatedPath::Rotation ? 4 : 3);
        if (channel.path == AnimatedPath::Translation) pose.translation = {v[0], v[1], v[2]};
        if (channel.path == AnimatedPath::Scale) pose.scale = {v[0], v[1], v[2]};
        if (channel.path == AnimatedPath::Rotation) pose.rotation = toQuat(v.data());
        pose.matrix.reset(); // glTF: an animated node is TRS
    }
    return poses;
}

} // namespace wrinkle
