// Beyond the lecture: the exact displaced-surface oracle (displaced_surface.h). A surface is a field F over
// model space, F > 0 outside (above the height field), F <= 0 inside, and a slab [t0, t1] of the ray that
// holds it; the march finds the first sign change and bisects it.
#include "core/displaced_surface.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/reference_raycast.h"

namespace wrinkle {
namespace {

constexpr float kTwoPi = 6.28318530717958647692f;
constexpr float kPi = 3.14159265358979323846f;
// The slab reaches a little below black, so that a texel of height 0 (exactly at the bottom) is found although
// the ray's last sample rounds to just above it.
constexpr float kBelowBlack = 1.0f + 1e-4f;

// One displaced surface as the march sees it.
struct Field {
    std::function<float(glm::vec3)> value;       // F(p)
    std::function<bool(glm::vec3)> outside;      // left the slab's top or sides: nothing more to hit
    std::function<glm::vec3(glm::vec3)> normal;  // the shading normal at a hit
    float uvLength = 1.0f;                       // model units per uv along the surface
};

// The ray's step: `uvStep` along the surface and scale / depthSteps across it, whichever is shorter.
float stepFor(glm::vec3 direction, glm::vec3 up, const Field& field, float scale, const DisplacedOptions& o) {
    float across = std::abs(glm::dot(direction, up));
    float along = std::sqrt(std::max(0.0f, 1.0f - across * across));
    float step = o.uvStep * field.uvLength / std::max(along, 1e-6f);
    return std::min(step, scale / float(o.depthSteps) / std::max(across, 1e-6f));
}

// First t in [t0, t1] where F <= 0, bisected; nullopt when the ray leaves first.
std::optional<float> firstCrossing(const Field& field, glm::vec3 origin, glm::vec3 direction, float t0, float t1,
                                   float step, int bisections) {
    float previous = t0;
    for (float t = t0; t <= t1 + step; t += step) {
        float tt = std::min(t, t1);
        glm::vec3 p = origin + tt * direction;
        if (tt > t0 && field.outside(p)) return std::nullopt;
        if (field.value(p) <= 0.0f) {
            if (tt == t0) return tt;
            float lo = previous, hi = tt;
            for (int i = 0; i < bisections; ++i) {
                float mid = 0.5f * (lo + hi);
                (field.value(origin + mid * direction) <= 0.0f ? hi : lo) = mid;
            }
            return hi;
        }
        previous = tt;
        if (tt == t1) break;
    }
    return std::nullopt;
}

// Hard shadow: does the ray from the hit toward the light meet the field again before it leaves the slab?
float lightVisibility(const Field& field, glm::vec3 hit, glm::vec3 light, glm::vec3 up, float scale,
                      const DisplacedOptions& o) {
    glm::vec3 toLight = light - hit;
    float distance = glm::length(toLight);
    glm::vec3 l = toLight / distance;
    float step = stepFor(l, up, field, scale, o);
    float inside = -1e-5f * scale; // the hit itself sits at F = 0
    for (float t = step; t < distance; t += step) {
        glm::vec3 p = hit + t * l;
        if (field.outside(p)) return 1.0f;
        if (field.value(p) < inside) return 0.0f;
    }
    return 1.0f;
}

DisplacedImage renderField(const ReferenceView& view, const glm::mat4& model, const Field& field, float scale,
                           const DisplacedOptions& o,
                           const std::function<bool(glm::vec3, glm::vec3, float&, float&, glm::vec3&)>& slab) {
    glm::vec3 light = worldToModelPoint(model, view.light.position);
    DisplacedImage out;
    out.colour = renderModelSpace(
        view, model,
        [&](glm::vec3 origin, glm::vec3 direction) {
            SurfaceHit s;
            float t0 = 0.0f, t1 = 0.0f;
            glm::vec3 up{0.0f};
            if (!slab(origin, direction, t0, t1, up)) return s;
            auto t = firstCrossing(field, origin, direction, t0, t1, stepFor(direction, up, field, scale, o),
                                   o.bisections);
            if (!t) return s;
            s.hit = true;
            s.position = origin + *t * direction;
            s.normal = field.normal(s.position);
            if (o.shadows) s.lightVisibility = lightVisibility(field, s.position, light, up, scale, o);
            return s;
        },
        &out.visibility);
    return out;
}

glm::vec2 sphereUv(glm::vec3 p) {
    float u = std::atan2(p.x, p.z) / kTwoPi;
    float v = std::acos(std::clamp(p.y / glm::length(p), -1.0f, 1.0f)) / kPi;
    return {u < 0.0f ? u + 1.0f : u, v};
}

// Entry and exit of |o + t d| = r (d unit); false when the ray misses.
bool sphereSpan(glm::vec3 o, glm::vec3 d, float r, float& near, float& far) {
    float b = glm::dot(o, d), c = glm::dot(o, o) - r * r, disc = b * b - c;
    if (disc < 0.0f) return false;
    near = -b - std::sqrt(disc);
    far = -b + std::sqrt(disc);
    return far > 0.0f;
}

} // namespace

DisplacedImage renderDisplacedQuad(const ReferenceView& view, const TexturedQuad& quad, const DisplacedHeight& height,
                                   const DisplacedOptions& options) {
    const float half = 0.5f * quad.size, s = height.scale;
    auto uvAt = [&](glm::vec3 p) { return glm::vec2((p.x + half) / quad.size, (half - p.y) / quad.size); };
    Field field;
    field.uvLength = quad.size;
    field.value = [&](glm::vec3 p) { return p.z - s * (height.height(uvAt(p)) - 1.0f); };
    field.outside = [&](glm::vec3 p) { return p.z > 0.0f || std::abs(p.x) > half || std::abs(p.y) > half; };
    field.normal = [&](glm::vec3 p) {
        glm::vec2 uv = uvAt(p);
        if (options.shadingNormal) return glm::normalize(options.shadingNormal(uv)); // T = +X, B = +Y, N = +Z
        glm::vec2 g = height.gradient(uv); // grad F = (-s h_u / size, +s h_v / size, 1): v grows along -y
        return glm::normalize(glm::vec3(-s * g.x / quad.size, s * g.y / quad.size, 1.0f));
    };
    auto slab = [&](glm::vec3 o, glm::vec3 d, float& t0, float& t1, glm::vec3& up) {
        up = {0.0f, 0.0f, 1.0f};
        if (!(o.z > 0.0f && d.z < 0.0f)) return false; // the front only, as with back-face culling
        t0 = -o.z / d.z;
        t1 = (-s * kBelowBlack - o.z) / d.z;
        glm::vec3 entry = o + t0 * d;
        return std::abs(entry.x) <= half && std::abs(entry.y) <= half;
    };
    return renderField(view, quad.model, field, s, options, slab);
}

DisplacedImage renderDisplacedSphere(const ReferenceView& view, const AnalyticSphere& sphere,
                                     const DisplacedHeight& height, const DisplacedOptions& options) {
    const float r = sphere.radius, s = height.scale;
    const glm::vec3 c = sphere.centre;
    Field field;
    field.uvLength = kPi * r;
    field.value = [&](glm::vec3 p) { return glm::length(p - c) - (r + s * (height.height(sphereUv(p - c)) - 1.0f)); };
    field.outside = [&](glm::vec3 p) { return glm::length(p - c) > r; };
    field.normal = [&](glm::vec3 world) {
        glm::vec3 p = world - c;
        float radius = glm::length(p);
        glm::vec3 n = p / radius;
        float rho2 = std::max(p.x * p.x + p.z * p.z, 1e-12f);
        float sinTheta = std::sqrt(rho2) / radius;
        glm::vec2 uv = sphereUv(p);
        if (options.shadingNormal) { // the map's frame: T = dP/du, B = -dP/dv (toward the image top), N
            glm::vec3 t = glm::normalize(glm::vec3(p.z, 0.0f, -p.x));
            glm::vec3 b = glm::cross(n, t);
            glm::vec3 m = glm::normalize(options.shadingNormal(uv));
            return glm::normalize(m.x * t + m.y * b + m.z * n);
        }
        // grad F = n - s (h_u grad u + h_v grad v): u = atan2(x, z) / 2pi, v = acos(y / |p|) / pi.
        glm::vec3 gradU = glm::vec3(p.z, 0.0f, -p.x) / (rho2 * kTwoPi);
        glm::vec3 gradV = -(glm::vec3(0.0f, 1.0f, 0.0f) - n * n.y) / (radius * std::max(sinTheta, 1e-6f) * kPi);
        glm::vec2 g = height.gradient(uv);
        return glm::normalize(n - s * (g.x * gradU + g.y * gradV));
    };
    auto slab = [&](glm::vec3 o, glm::vec3 d, float& t0, float& t1, glm::vec3& up) {
        float near = 0.0f, far = 0.0f;
        if (!sphereSpan(o - c, d, r, near, far) || near <= 0.0f) return false;
        t0 = near;
        float innerNear = 0.0f, innerFar = 0.0f;
        t1 = sphereSpan(o - c, d, r - s * kBelowBlack, innerNear, innerFar) ? innerNear : far;
        up = glm::normalize(o + near * d - c);
        return true;
    };
    return renderField(view, sphere.model, field, s, options, slab);
}

} // namespace wrinkle
