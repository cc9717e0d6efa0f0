// KHR_lights_punctual (glTF 2.0 extension): a node's light placed by the node's world transform ("Adding
// Light Instances to Nodes": the light sits at the node's origin and shines down its local -Z), with every
// property checked against the extension's schema; what does not fit is skipped with a warning.
#include <cmath>

#include "io/gltf/convert.h"

namespace wrinkle::io::gltf {

namespace {

bool finiteAll(const std::vector<double>& values) {
    for (double v : values)
        if (!std::isfinite(v)) return false;
    return true;
}

// The light index a node names in its KHR_lights_punctual extension object, or -1.
int nodeLightIndex(const tinygltf::Node& node) {
    auto it = node.extensions.find("KHR_lights_punctual");
    if (it == node.extensions.end() || !it->second.IsObject() || !it->second.Has("light")) return -1;
    const tinygltf::Value& index = it->second.Get("light");
    if (!index.IsNumber() && !index.IsInt()) return -2;
    double value = index.GetNumberAsDouble();
    return value >= 0.0 && value < 1e9 && value == std::floor(value) ? int(value) : -2;
}

} // namespace

std::optional<PunctualLight> placeLight(const tinygltf::Model& model, const tinygltf::Node& node,
                                        const glm::mat4& world, const std::string& what,
                                        std::vector<std::string>& warnings) {
    const int index = nodeLightIndex(node);
    if (index == -1) return std::nullopt;
    if (index < 0 || std::size_t(index) >= model.lights.size()) {
        warnings.push_back(what + ": KHR_lights_punctual light index does not exist; no light placed");
        return std::nullopt;
    }
    const tinygltf::Light& in = model.lights[std::size_t(index)];
    const std::string name = "light " + std::to_string(index);
    PunctualLight light;
    if (in.type == "point") light.type = LightType::Point;
    else if (in.type == "spot") light.type = LightType::Spot;
    else if (in.type == "directional") light.type = LightType::Directional;
    else {
        warnings.push_back(name + ": unknown type '" + in.type + "'; not used");
        return std::nullopt;
    }
    if (in.color.size() == 3 && finiteAll(in.color) && in.color[0] >= 0 && in.color[1] >= 0 && in.color[2] >= 0)
        light.color = glm::vec3(float(in.color[0]), float(in.color[1]), float(in.color[2]));
    else if (!in.color.empty())
        warnings.push_back(name + ": color must be three finite values >= 0; white used");
    if (!(std::isfinite(in.intensity) && in.intensity >= 0.0 && in.intensity < 1e30)) {
        warnings.push_back(name + ": intensity must be finite and >= 0; not used");
        return std::nullopt;
    }
    light.intensity = float(in.intensity);
    if (std::isfinite(in.range) && in.range > 0.0 && light.type != LightType::Directional)
        light.range = float(in.range);
    else if (in.range != 0.0 && light.type != LightType::Directional)
        warnings.push_back(name + ": range must be > 0; treated as infinite");
    if (light.type == LightType::Spot) {
        const double inner = in.spot.innerConeAngle, outer = in.spot.outerConeAngle;
        const double halfPi = 1.5707963267948966;
        if (std::isfinite(inner) && std::isfinite(outer) && inner >= 0.0 && inner < outer && outer <= halfPi) {
            light.innerConeAngle = float(inner);
            light.outerConeAngle = float(outer);
        } else {
            warnings.push_back(name + ": spot needs 0 <= innerConeAngle < outerConeAngle <= pi/2; defaults used");
            light.innerConeAngle = 0.0f;
            light.outerConeAngle = float(halfPi / 2.0);
        }
    }
    light.position = glm::vec3(world * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    const glm::vec3 direction = glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f);
    if (!(glm::length(direction) > 1e-12f) || !finiteAll({light.position.x, light.position.y, light.position.z})) {
        warnings.push_back(what + ": its transform collapses " + name + "'s direction; not used");
        return std::nullopt;
    }
    light.direction = glm::normalize(direction);
    return light;
}

} // namespace wrinkle::io::gltf
