// glTF 2.0 §3.7.2.1 vertex attributes beyond position, normal, tangent and the first uv set: a second
// TEXCOORD_n a material reads and COLOR_0 ("RGB or RGBA vertex color linear multiplier": float, or unsigned
// byte / unsigned short normalised), read into core's VertexExtras.
#include "core/error.h"
#include "io/gltf/convert.h"

namespace wrinkle::io::gltf {

namespace {

// The attribute `name` as floats, `components` per vertex (3 or 4 accepted for COLOR_0), checked.
std::vector<float> readFloats(const Source& source, const tinygltf::Model& model, int accessor, const std::string& name,
                              bool color, std::size_t vertexCount, int& components, const std::string& what) {
    const std::string use = name + " of " + what;
    AccessorData data = readAccessor(source, model, accessor, use);
    const std::string label = "accessor " + std::to_string(accessor) + " (" + use + ")";
    components = data.components;
    if (color ? (components != 3 && components != 4) : components != 2)
        source.fail(label + " has " + std::to_string(components) + " components per element; " + name + " needs " +
                    (color ? "3 or 4" : "2"));
    if (color && data.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT &&
        !(data.normalized && (data.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                              data.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)))
        source.fail(label + ": COLOR_0 must be float, or unsigned byte or short normalised (glTF 3.7.2.1)");
    if (data.count != vertexCount)
        source.fail(what + ": " + name + " has " + std::to_string(data.count) + " elements, POSITION has " +
                    std::to_string(vertexCount));
    return accessorFloats(source, data, label);
}

} // namespace

std::vector<VertexExtras> readVertexExtras(const Source& source, const tinygltf::Model& model,
                                           const tinygltf::Primitive& primitive, int& secondUvSet, bool readColors,
                                           std::size_t vertexCount, const std::string& what,
                                           std::vector<std::string>& warnings) {
    std::vector<float> uv1, color;
    int uvComponents = 2, colorComponents = 4;
    if (secondUvSet >= 0) {
        const std::string name = "TEXCOORD_" + std::to_string(secondUvSet);
        auto it = primitive.attributes.find(name);
        if (it == primitive.attributes.end()) {
            warnings.push_back(what + ": its material reads " + name + ", which it lacks; its first uv set is used");
            secondUvSet = -1;
        } else uv1 = readFloats(source, model, it->second, name, false, vertexCount, uvComponents, what);
    }
    if (auto it = primitive.attributes.find("COLOR_0"); readColors && it != primitive.attributes.end()) {
        try { // a colour the spec does not allow costs the colours, not the model
            color = readFloats(source, model, it->second, "COLOR_0", true, vertexCount, colorComponents, what);
        } catch (const Error& e) {
            warnings.push_back(source.reasonOf(e) + "; drawn without vertex colours");
        }
    }
    if (uv1.empty() && color.empty()) return {};
    std::vector<VertexExtras> extras(vertexCount);
    for (std::size_t i = 0; i < vertexCount; ++i) {
        if (!uv1.empty()) extras[i].uv1 = glm::vec2(uv1[2 * i], uv1[2 * i + 1]);
        if (color.empty()) continue;
        const float* c = &color[std::size_t(colorComponents) * i];
        extras[i].color = glm::vec4(c[0], c[1], c[2], colorComponents == 4 ? c[3] : 1.0f);
    }
    return extras;
}

} // namespace wrinkle::io::gltf
