// glTF 2.0 §3.7.3 node hierarchy, §3.7.3.3 skins (joints, inverseBindMatrices) and §3.11 animations
// (channels, samplers: input times, output values, interpolation) read into core types, every index and
// count checked so that posing cannot fail on a file the loader accepted (animation.h's sampler rules).
#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "core/error.h"
#include "io/gltf/convert.h"

namespace wrinkle::io::gltf {

namespace {

NodePose restPose(const Source& source, const tinygltf::Model& model, const tinygltf::Node& node,
                  const std::string& what) {
    NodePose pose;
    requireFinite(source, node.weights, what + " weights");
    if (node.matrix.size() == 16) {
        glm::mat4 m;
        for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = float(node.matrix[std::size_t(i)]); // column-major
        pose.matrix = m;
    }
    if (node.translation.size() == 3)
        pose.translation = {float(node.translation[0]), float(node.translation[1]), float(node.translation[2])};
    if (node.scale.size() == 3) pose.scale = {float(node.scale[0]), float(node.scale[1]), float(node.scale[2])};
    if (node.rotation.size() == 4) {
        glm::quat q(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]), float(node.rotation[2]));
        float length = glm::length(q);
        pose.rotation = length > 1e-6f ? q / length : glm::quat(1, 0, 0, 0); // the walk refuses a zero one
    }
    const std::vector<double>* weights = &node.weights;
    if (weights->empty() && node.mesh >= 0 && std::size_t(node.mesh) < model.meshes.size())
        weights = &model.meshes[std::size_t(node.mesh)].weights;
    requireFinite(source, *weights, what + " mesh weights");
    for (double w : *weights) pose.weights.push_back(float(w));
    return pose;
}

// §3.7.2.2: as many weights as the mesh has targets; extra weights are ignored (said once), missing ones are 0.
void warnExtraWeights(const tinygltf::Model& model, const tinygltf::Node& node, std::size_t index, std::size_t weights,
                      std::vector<std::string>& warnings) {
    if (node.mesh < 0 || std::size_t(node.mesh) >= model.meshes.size()) return;
    std::size_t targets = 0;
    for (const auto& p : model.meshes[std::size_t(node.mesh)].primitives) targets = std::max(targets, p.targets.size());
    if (weights > targets)
        warnings.push_back("node " + std::to_string(index) + ": " + std::to_string(weights) + " morph weights for " +
                           std::to_string(targets) + " targets; the extra ones are ignored");
}

GltfSkin readSkin(const Source& source, const tinygltf::Model& model, std::size_t index) {
    const tinygltf::Skin& skin = model.skins[index];
    const std::string what = "skin " + std::to_string(index);
    GltfSkin out;
    out.name = skin.name;
    if (skin.joints.empty()) source.fail(what + " has no joints");
    if (skin.joints.size() > 65536) source.fail(what + " has more than 65536 joints");
    for (int joint : skin.joints)
        if (joint < 0 || std::size_t(joint) >= model.nodes.size())
            source.fail(what + ": joint node " + std::to_string(joint) + " does not exist");
    out.joints = skin.joints;
    out.inverseBind.assign(skin.joints.size(), glm::mat4(1.0f));
    if (skin.inverseBindMatrices >= 0) {
        std::string use = "inverseBindMatrices of " + what;
        AccessorData data = readAccessor(source, model, skin.inverseBindMatrices, use);
        if (data.components != 16 || data.count < skin.joints.size())
            source.fail("accessor " + std::to_string(skin.inverseBindMatrices) + " (" + use + ") needs " +
                        std::to_string(skin.joints.size()) + " MAT4 elements");
        std::vector<float> values = accessorFloats(source, data, use);
        for (std::size_t j = 0; j < out.inverseBind.size(); ++j)
            out.inverseBind[j] = glm::make_mat4(values.data() + 16 * j);
    }
    return out;
}

AnimatedPath pathOf(const std::string& path) {
    if (path == "rotation") return AnimatedPath::Rotation;
    if (path == "scale") return AnimatedPath::Scale;
    if (path == "weights") return AnimatedPath::Weights;
    return AnimatedPath::Translation;
}

AnimationSampler readSampler(const Source& source, const tinygltf::Model& model, const tinygltf::AnimationSampler& s,
                             const std::string& what) {
    AnimationSampler out;
    if (s.interpolation == "STEP") out.interpolation = Interpolation::Step;
    else if (s.interpolation == "CUBICSPLINE") out.interpolation = Interpolation::CubicSpline;
    else if (s.interpolation.empty() || s.interpolation == "LINEAR") out.interpolation = Interpolation::Linear;
    else source.fail(what + ": unknown interpolation '" + s.interpolation + "'");
    AccessorData input = readAccessor(source, model, s.input, "input of " + what);
    if (input.components != 1) source.fail(what + ": its input (keyframe times) is not SCALAR");
    out.times = accessorFloats(source, input, "input of " + what);
    AccessorData output = readAccessor(source, model, s.output, "output of " + what);
    out.values = accessorFloats(source, output, "output of " + what);
    const std::size_t perKey = out.interpolation == Interpolation::CubicSpline ? 3 : 1;
    const std::size_t keys = out.times.size();
    if (keys == 0 || out.values.size() % (keys * perKey) != 0)
        source.fail(what + ": " + std::to_string(keys) + " keyframes but " + std::to_string(out.values.size()) +
                    " output values");
    out.components = int(out.values.size() / (keys * perKey));
    for (std::size_t k = 1; k < keys; ++k)
        if (!(out.times[k] > out.times[k - 1])) source.fail(what + ": keyframe times do not increase");
    return out;
}

Animation readAnimation(const Source& source, const tinygltf::Model& model, std::size_t index,
                        std::vector<std::string>& warnings) {
    const tinygltf::Animation& animation = model.animations[index];
    const std::string what = "animation " + std::to_string(index);
    Animation out;
    out.name = animation.name;
    for (std::size_t s = 0; s < animation.samplers.size(); ++s)
        out.samplers.push_back(readSampler(source, model, animation.samplers[s], what + " sampler " + std::to_string(s)));
    for (std::size_t c = 0; c < animation.channels.size(); ++c) {
        const tinygltf::AnimationChannel& channel = animation.channels[c];
        const std::string where = what + " channel " + std::to_string(c);
        const std::string& path = channel.target_path;
        if (path != "translation" && path != "rotation" && path != "scale" && path != "weights") {
            warnings.push_back(where + ": target path '" + path + "' is not supported; ignored");
            continue;
        }
        if (channel.target_node < 0) continue; // §3.11: "When undefined, the animated object MAY be defined by an extension"
        if (std::size_t(channel.target_node) >= model.nodes.size())
            source.fail(where + ": node " + std::to_string(channel.target_node) + " does not exist");
        if (channel.sampler < 0 || std::size_t(channel.sampler) >= out.samplers.size())
            source.fail(where + ": sampler " + std::to_string(channel.sampler) + " does not exist");
        AnimatedPath animated = pathOf(path);
        int components = out.samplers[std::size_t(channel.sampler)].components;
        int needed = animated == AnimatedPath::Rotation ? 4 : animated == AnimatedPath::Weights ? components : 3;
        if (components != needed)
            source.fail(where + ": its sampler gives " + std::to_string(components) + " values per keyframe, " + path +
                        " needs " + std::to_string(needed));
        out.channels.push_back({channel.target_node, animated, channel.sampler});
    }
    return out;
}

} // namespace

std::shared_ptr<const GltfRig> readRig(const Source& source, const tinygltf::Model& model,
                                       std::vector<std::string>& warnings) {
    auto rig = std::make_shared<GltfRig>();
    rig->nodes.resize(model.nodes.size());
    for (std::size_t n = 0; n < model.nodes.size(); ++n) {
        const tinygltf::Node& node = model.nodes[n];
        GltfRigNode& out = rig->nodes[n];
        out.rest = restPose(source, model, node, "node " + std::to_string(n));
        if (node.skin >= 0 && std::size_t(node.skin) < model.skins.size()) out.skin = node.skin;
        else if (node.skin >= 0)
            warnings.push_back("node " + std::to_string(n) + ": skin " + std::to_string(node.skin) +
                               " does not exist; its mesh is drawn in its bind pose");
        warnExtraWeights(model, node, n, out.rest.weights.size(), warnings);
        for (int child : node.children)
            if (child >= 0 && std::size_t(child) < model.nodes.size()) rig->nodes[std::size_t(child)].parent = int(n);
    }
    // A broken skin or animation costs what it animates, not the file: the model is still drawn.
    for (std::size_t s = 0; s < model.skins.size(); ++s) {
        try {
            rig->skins.push_back(readSkin(source, model, s));
        } catch (const Error& e) {
            warnings.push_back(source.reasonOf(e) + "; the meshes bound to skin " + std::to_string(s) +
                               " are drawn in their bind pose");
            rig->skins.emplace_back();
        }
    }
    for (std::size_t a = 0; a < model.animations.size(); ++a) {
        try {
            rig->animations.push_back(readAnimation(source, model, a, warnings));
            rig->animationProblems.emplace_back();
        } catch (const Error& e) {
            rig->animationProblems.push_back(source.reasonOf(e));
            warnings.push_back(rig->animationProblems.back() + "; that animation cannot be played");
            rig->animations.push_back(Animation{model.animations[a].name, {}, {}});
        }
    }
    return rig;
}

} // namespace wrinkle::io::gltf
