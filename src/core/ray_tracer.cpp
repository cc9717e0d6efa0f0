// Whitted ray tracing on the CPU (see ray_tracer.h): a stack traversal of the SAH BVH with exact (double)
// Moeller-Trumbore triangle tests, then the raster modes' shading at every hit.
#include "core/ray_tracer.h"

#include <cmath>

#include "core/texture_sampling.h"
#include "trace_constants.h"

namespace wrinkle {
namespace {

using dvec3 = glm::dvec3;

// Moeller-Trumbore in double: the ray parameter and barycentrics of the hit, or none (parallel, outside,
// or a back face that `cullBack` skips). Front faces wind counter-clockwise seen from the ray.
bool intersectTriangle(const TraceScene& scene, std::uint32_t index, const Ray& ray, bool cullBack, double& t,
                       double& b1, double& b2) {
    const TraceTriangle& tri = scene.triangles[index];
    dvec3 p0 = dvec3(glm::vec3(scene.vertices[tri.v[0]].position));
    dvec3 e1 = dvec3(glm::vec3(scene.vertices[tri.v[1]].position)) - p0;
    dvec3 e2 = dvec3(glm::vec3(scene.vertices[tri.v[2]].position)) - p0;
    dvec3 d = dvec3(ray.direction);
    dvec3 p = glm::cross(d, e2);
    double det = glm::dot(e1, p);
    cullBack = cullBack && !scene.materials[tri.material].doubleSided;
    if (det == 0.0 || (cullBack && det < 0.0)) return false; // det = -d.Ng: < 0 is a back face
    double inv = 1.0 / det;
    dvec3 s = dvec3(ray.origin) - p0;
    b1 = glm::dot(s, p) * inv;
    if (b1 < 0.0 || b1 > 1.0) return false;
    dvec3 q = glm::cross(s, e1);
    b2 = glm::dot(d, q) * inv;
    if (b2 < 0.0 || b1 + b2 > 1.0) return false;
    t = glm::dot(e2, q) * inv;
    return true;
}

bool hitsBox(const BvhNode& node, const Ray& ray, glm::vec3 inverse, float tMin, float tMax) {
    glm::vec3 t0 = (node.min - ray.origin) * inverse, t1 = (node.max - ray.origin) * inverse;
    glm::vec3 lo = glm::min(t0, t1), hi = glm::max(t0, t1);
    float enter = std::max(std::max(lo.x, lo.y), std::max(lo.z, tMin));
    float leave = std::min(std::min(hi.x, hi.y), std::min(hi.z, tMax));
    return enter <= leave;
}

// Visits every leaf whose box the ray meets; `test` returns true to stop.
template <typename Test>
void traverse(const TraceScene& scene, const Ray& ray, float tMin, const float& tMax, Test test) {
    if (scene.bvh.nodes.empty()) return;
    glm::vec3 inverse = 1.0f / ray.direction;
    int stack[kBvhMaxDepth + 1];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const BvhNode& node = scene.bvh.nodes[std::size_t(stack[--top])];
        if (!hitsBox(node, ray, inverse, tMin, tMax)) continue;
        if (node.count > 0) {
            for (int i = 0; i < node.count; ++i)
                if (test(std::uint32_t(node.first + i))) return;
        } else {
            stack[top++] = node.first + 1;
            stack[top++] = node.first;
        }
    }
}

glm::vec3 fresnelWeight(const SurfacePoint& s, glm::vec3 v) {
    glm::vec3 f0 = glm::mix(glm::vec3(kDielectricF0), s.baseColor, s.material->surface.metallic);
    return schlickFresnel(f0, std::max(glm::dot(s.normal, v), 0.0f));
}

// Ambient plus every light the point sees (or every light, with shadows off), through brdf.h.
glm::vec3 shadeLocal(const TraceScene& scene, const SurfacePoint& s, glm::vec3 v, const TraceOptions& options,
                     TraceStats* stats) {
    Material m = s.material->surface;
    m.baseColor = s.baseColor;
    glm::vec3 colour = scene.ambient * s.baseColor;
    for (const TraceLight& light : scene.lights) {
        glm::vec3 toLight = light.position - s.position;
        float distance = glm::length(toLight);
        glm::vec3 l = toLight / distance;
        if (options.shadows) {
            Ray shadow{offsetRayOrigin(s.position, glm::dot(l, s.geometricNormal) >= 0.0f ? s.geometricNormal
                                                                                            : -s.geometricNormal),
                       l};
            if (stats != nullptr) ++stats->rays;
            if (anyHit(scene, shadow, 0.0f, glm::length(light.position - shadow.origin))) continue;
        }
        colour += shade(options.brdf, m, LightSample{light.radiance, glm::vec3(0.0f)}, s.normal, l, v);
    }
    return colour;
}

} // namespace

glm::vec3 offsetRayOrigin(glm::vec3 position, glm::vec3 towardSide) {
    float scale = std::max(std::max(std::abs(position.x), std::abs(position.y)), std::abs(position.z)) + 1.0f;
    return position + towardSide * float(WRINKLE_RAY_OFFSET) * scale;
}

std::optional<TraceHit> closestHit(const TraceScene& scene, const Ray& ray, float tMin, float tMax) {
    std::optional<TraceHit> best;
    float limit = tMax;
    traverse(scene, ray, tMin, limit, [&](std::uint32_t tri) {
        double t, b1, b2;
        if (intersectTriangle(scene, tri, ray, true, t, b1, b2) && t > tMin && t < limit) {
            limit = float(t);
            best = TraceHit{float(t), tri, float(b1), float(b2)};
        }
        return false;
    });
    return best;
}

bool anyHit(const TraceScene& scene, const Ray& ray, float tMin, float tMax) {
    bool found = false;
    traverse(scene, ray, tMin, tMax, [&](std::uint32_t tri) {
        double t, b1, b2;
        found = intersectTriangle(scene, tri, ray, false, t, b1, b2) && t > tMin && t < tMax;
        return found;
    });
    return found;
}

SurfacePoint surfaceAt(const TraceScene& scene, const Ray& ray, const TraceHit& hit, const TraceOptions& options) {
    const TraceTriangle& tri = scene.triangles[hit.triangle];
    const TraceVertex& a = scene.vertices[tri.v[0]];
    const TraceVertex& b = scene.vertices[tri.v[1]];
    const TraceVertex& c = scene.vertices[tri.v[2]];
    float b0 = 1.0f - hit.b1 - hit.b2;
    auto lerp = [&](const glm::vec4& x, const glm::vec4& y, const glm::vec4& z) { return b0 * x + hit.b1 * y + hit.b2 * z; };
    SurfacePoint s;
    s.material = &scene.materials[tri.material];
    s.position = ray.origin + hit.t * ray.direction;
    glm::vec3 ng = glm::normalize(glm::cross(glm::vec3(b.position - a.position), glm::vec3(c.position - a.position)));
    bool backFace = glm::dot(ng, ray.direction) > 0.0f;
    s.geometricNormal = backFace ? -ng : ng;
    glm::vec2 uv = glm::vec2(lerp(a.uv, b.uv, c.uv));
    // The frame of shaders/lib/frame.glsl makeFrame: N normalised, T orthonormalised against it, B = (N x T) w.
    glm::vec4 tangent = lerp(a.tangent, b.tangent, c.tangent);
    glm::vec3 n = glm::normalize(glm::vec3(lerp(a.normal, b.normal, c.normal)));
    glm::vec3 t = glm::normalize(glm::vec3(tangent) - n * glm::dot(n, glm::vec3(tangent)));
    glm::vec3 bt = glm::cross(n, t) * (tangent.w < 0.0f ? -1.0f : 1.0f);
    const TraceMaterial& m = *s.material;
    if (options.normalMaps && m.normal != nullptr) {
        glm::vec3 texel = glm::vec3(sampleBilinear(*m.normal, uv, m.clampToEdge, false));
        glm::vec3 tn = glm::normalize((texel * 2.0f - 1.0f) * glm::vec3(m.normalScale, m.normalScale, 1.0f));
        n = glm::normalize(t * tn.x + bt * tn.y + n * tn.z);
    }
    s.normal = (m.doubleSided && backFace) ? -n : n; // material.glsl faceForward
    s.baseColor = m.surface.baseColor;
    if (m.baseColor != nullptr) s.baseColor *= glm::vec3(sampleBilinear(*m.baseColor, uv, m.clampToEdge, true));
    return s;
}

glm::vec3 traceRay(const TraceScene& scene, const Ray& primary, const TraceOptions& options, TraceStats* stats) {
    glm::vec3 colour{0.0f}, weight{1.0f};
    Ray ray = primary;
    for (int depth = 0;; ++depth) {
        std::optional<TraceHit> hit = closestHit(scene, ray, 0.0f, 1e30f);
        if (stats != nullptr) ++stats->rays;
        if (!hit) return colour + weight * scene.background;
        SurfacePoint s = surfaceAt(scene, ray, *hit, options);
        glm::vec3 v = -ray.direction;
        colour += weight * shadeLocal(scene, s, v, options, stats);
        if (depth >= options.bounces) return colour;
        weight *= fresnelWeight(s, v);
        glm::vec3 r = glm::reflect(ray.direction, s.normal);
        // A bumped normal may send the mirror ray under the surface: it leaves from the side it heads to.
        ray = {offsetRayOrigin(s.position, glm::dot(r, s.geometricNormal) >= 0.0f ? s.geometricNormal
                                                                                   : -s.geometricNormal),
               r};
    }
}

ImageF traceImage(const TraceScene& scene, int width, int height, const TraceOptions& options, TraceStats* stats) {
    ImageF image(width, height, 4);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            Ray ray = pixelRay(scene.camera, width, height, x, y);
            glm::vec3 c = traceRay(scene, ray, options, stats);
            for (int k = 0; k < 3; ++k) image.at(x, y, k) = c[k];
            image.at(x, y, 3) = closestHit(scene, ray, 0.0f, 1e30f) ? 1.0f : 0.0f;
        }
    return image;
}

void buildTraceBvh(TraceScene& scene) {
    std::vector<glm::vec3> corners;
    corners.reserve(scene.triangles.size() * 3);
    for (const TraceTriangle& t : scene.triangles)
        for (std::uint32_t v : t.v) corners.push_back(glm::vec3(scene.vertices[v].position));
    scene.bvh = buildBvh(corners);
    std::vector<TraceTriangle> ordered;
    ordered.reserve(scene.triangles.size());
    for (std::uint32_t i : scene.bvh.triangleOrder) ordered.push_back(scene.triangles[i]);
    scene.triangles = std::move(ordered);
}

} // namespace wrinkle
