// Exact CPU reference images: per-pixel ray casting in model space (slide "Simple model", per-fragment
// lighting with every vector normalised per pixel; slide "Normal Mapping in tangent space" for the quad).
#include "core/reference_renderer.h"

#include "core/reference_raycast.h"

#include <cmath>

namespace wrinkle {

TangentNormalFn tangentNormalFromHeight(HeightFn height, float quadSize, float uvStep) {
    return [height = std::move(height), quadSize, uvStep](glm::vec2 uv) {
        glm::vec2 du{uvStep, 0.0f};
        glm::vec2 dv{0.0f, uvStep};
        float perUv = 1.0f / (2.0f * uvStep * quadSize); // model units per uv: quadSize
        float dhdx = (height(uv + du) - height(uv - du)) * perUv;
        float dhdy = -(height(uv + dv) - height(uv - dv)) * perUv; // +y is -v
        return glm::normalize(glm::vec3(-dhdx, -dhdy, 1.0f));
    };
}

ImageF renderReferenceSphere(const ReferenceView& view, const AnalyticSphere& sphere) {
    return renderModelSpace(view, sphere.model, [&](glm::vec3 origin, glm::vec3 direction) {
        // |o + t d - c|^2 = r^2 with |d| = 1: t = -b - sqrt(b^2 - c), the nearer root.
        glm::vec3 oc = origin - sphere.centre;
        float b = glm::dot(oc, direction);
        float c = glm::dot(oc, oc) - sphere.radius * sphere.radius;
        float discriminant = b * b - c;
        SurfaceHit s;
        if (discriminant < 0.0f) return s;
        float t = -b - std::sqrt(discriminant);
        if (t <= 0.0f) return s;
        s.hit = true;
        s.position = origin + t * direction;
        s.normal = glm::normalize(s.position - sphere.centre);
        return s;
    });
}

ImageF renderReferenceQuad(const ReferenceView& view, const TexturedQuad& quad) {
    const glm::vec3 tangent{1.0f, 0.0f, 0.0f}, bitangent{0.0f, 1.0f, 0.0f}, normal{0.0f, 0.0f, 1.0f};
    return renderModelSpace(view, quad.model, [&](glm::vec3 origin, glm::vec3 direction) {
        SurfaceHit s;
        if (!(origin.z > 0.0f && direction.z < 0.0f)) return s; // behind the quad, or parallel to it
        s.position = origin - (origin.z / direction.z) * direction;
        s.position.z = 0.0f;
        float half = 0.5f * quad.size;
        if (std::abs(s.position.x) > half || std::abs(s.position.y) > half) return s;
        s.hit = true;
        glm::vec2 uv{(s.position.x + half) / quad.size, (half - s.position.y) / quad.size};
        glm::vec3 n = quad.tangentNormal ? glm::normalize(quad.tangentNormal(uv)) : normal;
        s.normal = glm::normalize(n.x * tangent + n.y * bitangent + n.z * normal);
        return s;
    });
}

} // namespace wrinkle
