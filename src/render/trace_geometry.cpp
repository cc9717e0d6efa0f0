#include "render/trace_geometry.h"

#include "core/spaces.h"
#include "core/timings.h"

namespace wrinkle::render {

std::vector<TraceLight> traceLights(const Scene& scene) {
    return {TraceLight{scene.light.position, scene.light.color * scene.light.intensity}};
}

TraceScene makeTraceScene(const Scene& scene) {
    timings::Scope timed("bvh");
    TraceScene out;
    out.camera = scene.camera;
    out.ambient = scene.ambient;
    out.lights = traceLights(scene);
    for (const SceneObject& object : scene.objects) {
        auto materialIndex = std::uint32_t(out.materials.size());
        TraceMaterial m;
        m.surface = object.material;
        m.alpha = object.alphaFactor;
        m.normalScale = object.maps.normalScale;
        m.doubleSided = object.doubleSided;
        m.clampToEdge = object.maps.clampToEdge;
        m.baseColor = object.maps.baseColor.get();
        m.normal = object.maps.normal.get();
        out.materials.push_back(m);

        glm::mat3 linear(object.model);
        glm::mat3 normalToWorld = glm::transpose(glm::inverse(linear));
        bool mirrored = glm::determinant(linear) < 0.0f;
        auto base = std::uint32_t(out.vertices.size());
        for (const Vertex& v : object.mesh->vertices) {
            TraceVertex t;
            t.position = glm::vec4(glm::vec3(object.model * glm::vec4(v.position, 1.0f)), 1.0f);
            t.normal = glm::vec4(glm::normalize(normalToWorld * v.normal), 0.0f);
            t.tangent = glm::vec4(linear * glm::vec3(v.tangent), mirrored ? -v.tangent.w : v.tangent.w);
            t.uv = glm::vec4(v.uv, 0.0f, 0.0f);
            out.vertices.push_back(t);
        }
        const auto& idx = object.mesh->indices;
        for (std::size_t i = 0; i + 2 < idx.size(); i += 3) {
            // A mirrored node's mesh comes with its winding already reversed (io/gltf/loader.cpp mirrorMesh).
            out.triangles.push_back({{base + idx[i], base + idx[i + 1], base + idx[i + 2]}, materialIndex});
        }
    }
    buildTraceBvh(out);
    return out;
}

} // namespace wrinkle::render
