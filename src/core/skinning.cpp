#include "core/skinning.h"

#include <cmath>

#include "core/error.h"
#include "core/tangent_frames.h"

namespace wrinkle {

namespace {
// T made perpendicular to N and unit length; any perpendicular when T lies along N.
glm::vec3 orthonormalised(glm::vec3 t, glm::vec3 n) {
    glm::vec3 perpendicular = t - glm::dot(n, t) * n;
    float length = glm::length(perpendicular);
    // Relative to |t|: what is left of a T along N is rounding noise, and noise has no direction.
    return length > 1e-4f * glm::length(t) ? perpendicular / length : anyPerpendicular(n);
}

glm::vec3 unitOr(glm::vec3 v, glm::vec3 fallback) {
    float length = glm::length(v);
    return length > 1e-20f ? v / length : fallback;
}
} // namespace

Mesh skinMesh(const Mesh& bind, const SkinInfluences& influences, const std::vector<glm::mat4>& jointMatrices,
              std::size_t* mirroredVertices) {
    const std::size_t count = bind.vertices.size();
    if (influences.joints.size() != count || influences.weights.size() != count)
        throw Error("skin: " + std::to_string(influences.joints.size()) + " joint sets and " +
                    std::to_string(influences.weights.size()) + " weight sets for " + std::to_string(count) +
                    " vertices");
    Mesh posed = bind;
    std::size_t mirrored = 0;
    for (std::size_t v = 0; v < count; ++v) {
        glm::mat4 m(0.0f);
        float total = 0.0f;
        for (std::size_t i = 0; i < 8; ++i) {
            float w = influences.weights[v][i];
            if (w == 0.0f) continue;
            std::uint16_t joint = influences.joints[v][i];
            if (joint >= jointMatrices.size())
                throw Error("skin: vertex " + std::to_string(v) + " names joint " + std::to_string(joint) + " of " +
                            std::to_string(jointMatrices.size()));
            m += w * jointMatrices[joint];
            total += w;
        }
        if (!(total > 0.0f)) continue; // no influence: the vertex stays in the bind pose
        m /= total;
        const glm::mat3 linear(m);
        const float determinant = glm::determinant(linear);
        if (determinant < 0.0f) ++mirrored;
        Vertex& out = posed.vertices[v];
        const Vertex& in = bind.vertices[v];
        out.position = glm::vec3(m * glm::vec4(in.position, 1.0f));
        glm::vec3 n = std::abs(determinant) > 1e-30f ? glm::transpose(glm::inverse(linear)) * in.normal : in.normal;
        out.normal = unitOr(n, in.normal);
        glm::vec3 t = orthonormalised(linear * glm::vec3(in.tangent), out.normal);
        out.tangent = glm::vec4(t, determinant < 0.0f ? -in.tangent.w : in.tangent.w);
    }
    if (mirroredVertices) *mirroredVertices = mirrored;
    return posed;
}

Mesh morphMesh(const Mesh& base, const std::vector<MorphTarget>& targets, const std::vector<float>& weights) {
    if (weights.size() > targets.size())
        throw Error("morph: " + std::to_string(weights.size()) + " weights for " + std::to_string(targets.size()) +
                    " targets");
    const std::size_t count = base.vertices.size();
    for (const MorphTarget& target : targets)
        for (const auto* attribute : {&target.positions, &target.normals, &target.tangents})
            if (!attribute->empty() && attribute->size() != count)
                throw Error("morph: a target has " + std::to_string(attribute->size()) + " values for " +
                            std::to_string(count) + " vertices");
    Mesh morphed = base;
    for (std::size_t k = 0; k < weights.size(); ++k) {
        const float w = weights[k];
        if (w == 0.0f) continue;
        const MorphTarget& target = targets[k];
        for (std::size_t v = 0; v < count; ++v) {
            Vertex& out = morphed.vertices[v];
            if (!target.positions.empty()) out.position += w * target.positions[v];
            if (!target.normals.empty()) out.normal += w * target.normals[v];
            if (!target.tangents.empty()) out.tangent += glm::vec4(w * target.tangents[v], 0.0f);
        }
    }
    for (std::size_t v = 0; v < count; ++v) {
        Vertex& out = morphed.vertices[v];
        out.normal = unitOr(out.normal, base.vertices[v].normal);
        out.tangent = glm::vec4(orthonormalised(glm::vec3(out.tangent), out.normal), base.vertices[v].tangent.w);
    }
    return morphed;
}

} // namespace wrinkle
