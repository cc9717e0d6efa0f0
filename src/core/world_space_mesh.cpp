// Slide "Space Transforms": vertices, normals (inverse transpose) and tangents moved model -> world once.
#include "core/world_space_mesh.h"

#include <cmath>
#include <utility>

#include "core/spaces.h"

namespace wrinkle {

namespace {
glm::vec3 anyPerpendicular(glm::vec3 n) {
    glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
    return glm::normalize(glm::cross(n, axis));
}
} // namespace

Vertex vertexInWorldSpace(const Vertex& vertex, const glm::mat4& model, const glm::mat3& normalMatrix,
                          float reflection) {
    Vertex out = vertex;
    out.position = transformPoint(model, vertex.position);
    glm::vec3 n = normalMatrix * vertex.normal;
    out.normal = glm::length(n) > 0.0f ? glm::normalize(n) : vertex.normal;
    // M t stays perpendicular to M^-T n (n.t = 0 is kept: (M^-T n).(M t) = n.t); projected again for rounding.
    glm::vec3 t = glm::mat3(model) * glm::vec3(vertex.tangent);
    t -= out.normal * glm::dot(out.normal, t);
    t = glm::length(t) > 1e-20f ? glm::normalize(t) : anyPerpendicular(out.normal);
    // A mirroring M turns cross(N, T) around: the handedness flips so the bitangent keeps following dP/dv.
    out.tangent = glm::vec4(t, vertex.tangent.w * reflection);
    return out;
}

Mesh meshInWorldSpace(const Mesh& mesh, const glm::mat4& model) {
    Mesh out = mesh;
    const glm::mat3 normals = normalMatrix(model);
    const float reflection = reflectionSign(model);
    for (Vertex& v : out.vertices) v = vertexInWorldSpace(v, model, normals, reflection);
    if (reflection < 0.0f) // front faces stay counter-clockwise in world space
        for (std::size_t t = 0; t < out.triangleCount(); ++t) std::swap(out.indices[3 * t + 1], out.indices[3 * t + 2]);
    return out;
}

} // namespace wrinkle
