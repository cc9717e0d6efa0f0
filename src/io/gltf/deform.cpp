// glTF 2.0 §3.7.3.3 (JOINTS_n / WEIGHTS_n vertex attributes) and §3.7.2.2 (morph targets: POSITION, NORMAL
// and TANGENT displacements) read per vertex of the converted mesh: a vertex the loader unwelded or split
// takes its source vertex's values, so the posed mesh deforms exactly as the file's would.
#include <cmath>

#include "io/gltf/convert.h"

namespace wrinkle::io::gltf {

namespace {

std::vector<float> vertexAttribute(const Source& source, const tinygltf::Model& model, int accessor, int components,
                                   std::size_t vertexCount, const std::string& use) {
    AccessorData data = readAccessor(source, model, accessor, use);
    if (data.components != components || data.count != vertexCount)
        source.fail("accessor " + std::to_string(accessor) + " (" + use + ") needs " + std::to_string(vertexCount) +
                    " elements of " + std::to_string(components) + " components");
    return accessorFloats(source, data, "accessor " + std::to_string(accessor) + " (" + use + ")");
}

// JOINTS_set / WEIGHTS_set into influence slots 4*set .. 4*set+3.
void readInfluences(const Source& source, const tinygltf::Model& model, const tinygltf::Primitive& primitive, int set,
                    const std::vector<std::uint32_t>& sourceVertex, std::size_t vertexCount, const std::string& what,
                    SkinInfluences& out) {
    const std::string jointsName = "JOINTS_" + std::to_string(set), weightsName = "WEIGHTS_" + std::to_string(set);
    auto joints = primitive.attributes.find(jointsName), weights = primitive.attributes.find(weightsName);
    if (joints == primitive.attributes.end() && weights == primitive.attributes.end()) return;
    if (joints == primitive.attributes.end() || weights == primitive.attributes.end())
        source.fail(what + ": " + (joints == primitive.attributes.end() ? weightsName + " without " + jointsName
                                                                          : jointsName + " without " + weightsName));
    std::vector<float> j = vertexAttribute(source, model, joints->second, 4, vertexCount, jointsName + " of " + what);
    std::vector<float> w = vertexAttribute(source, model, weights->second, 4, vertexCount, weightsName + " of " + what);
    out.joints.resize(sourceVertex.size());
    out.weights.resize(sourceVertex.size());
    for (std::size_t v = 0; v < sourceVertex.size(); ++v)
        for (std::size_t c = 0; c < 4; ++c) {
            const std::size_t from = 4 * std::size_t(sourceVertex[v]) + c, slot = 4 * std::size_t(set) + c;
            if (!(j[from] >= 0.0f && j[from] < 65536.0f && j[from] == std::floor(j[from])))
                source.fail(what + ": " + jointsName + " holds " + std::to_string(j[from]) + ", not a joint index");
            if (!(w[from] >= 0.0f)) source.fail(what + ": " + weightsName + " holds a negative weight");
            out.joints[v][slot] = std::uint16_t(j[from]);
            out.weights[v][slot] = w[from];
        }
}

std::vector<glm::vec3> perVertex(const std::vector<float>& values, const std::vector<std::uint32_t>& sourceVertex) {
    std::vector<glm::vec3> out(sourceVertex.size());
    for (std::size_t v = 0; v < out.size(); ++v) {
        const float* p = values.data() + 3 * std::size_t(sourceVertex[v]);
        out[v] = glm::vec3(p[0], p[1], p[2]);
    }
    return out;
}

} // namespace

bool isDeformable(const tinygltf::Primitive& primitive) {
    return !primitive.targets.empty() || primitive.attributes.count("JOINTS_0") || primitive.attributes.count("WEIGHTS_0");
}

std::shared_ptr<const GltfDeformation> readDeformation(const Source& source, const tinygltf::Model& model,
                                                       const tinygltf::Primitive& primitive,
                                                       const std::vector<std::uint32_t>& sourceVertex,
                                                       std::size_t vertexCount, const std::string& what) {
    auto out = std::make_shared<GltfDeformation>();
    readInfluences(source, model, primitive, 0, sourceVertex, vertexCount, what, out->influences);
    if (!out->influences.joints.empty()) // up to 8 influences: JOINTS_1 / WEIGHTS_1 fill slots 4..7
        readInfluences(source, model, primitive, 1, sourceVertex, vertexCount, what, out->influences);
    for (std::size_t t = 0; t < primitive.targets.size(); ++t) {
        MorphTarget target;
        const std::string where = what + " morph target " + std::to_string(t);
        for (const auto& [name, accessor] : primitive.targets[t]) {
            if (name != "POSITION" && name != "NORMAL" && name != "TANGENT") continue; // §3.7.2.2: others MAY be
            auto values = perVertex(vertexAttribute(source, model, accessor, 3, vertexCount, name + " of " + where),
                                    sourceVertex);
            (name == "POSITION" ? target.positions : name == "NORMAL" ? target.normals : target.tangents) = std::move(values);
        }
        out->targets.push_back(std::move(target));
    }
    return out;
}

} // namespace wrinkle::io::gltf
