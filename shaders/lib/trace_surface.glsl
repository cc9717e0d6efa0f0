// Slide "Illumination models" — "they all need a normal vector at the illumination point": what a ray hit is
// shaded with, made exactly as a rasterised fragment makes it. N, T, w and uv interpolated from the vertices
// (barycentrics at the hit = the rasteriser's perspective-correct interpolation at a pixel centre), the frame
// of frame.glsl, the normal map decoded by tangent_normal.glsl and taken through the TBN, base colour x texture.
#ifndef WRINKLE_TRACE_SURFACE_GLSL
#define WRINKLE_TRACE_SURFACE_GLSL

#include "trace_scene.glsl"
#include "frame.glsl"
#include "tangent_normal.glsl"
#include "brdf.glsl"

// The materials' textures, one slot per textured material; a slot is read with a dynamically uniform index
// (the loop's), so no descriptor-indexing feature is needed.
layout(set = 0, binding = 7) uniform sampler2D traceBaseColorMaps[WRINKLE_TRACE_TEXTURE_SLOTS];
layout(set = 0, binding = 8) uniform sampler2D traceNormalMaps[WRINKLE_TRACE_TEXTURE_SLOTS];

vec4 sampleBaseColor(int slot, vec2 uv, vec2 dx, vec2 dy) {
    vec4 texel = vec4(1.0);
    for (int i = 0; i < WRINKLE_TRACE_TEXTURE_SLOTS; ++i)
        if (i == slot) texel = textureGrad(traceBaseColorMaps[i], uv, dx, dy);
    return texel;
}

vec3 sampleNormalTexel(int slot, vec2 uv, vec2 dx, vec2 dy) {
    vec3 texel = vec3(0.5, 0.5, 1.0);
    for (int i = 0; i < WRINKLE_TRACE_TEXTURE_SLOTS; ++i)
        if (i == slot) texel = textureGrad(traceNormalMaps[i], uv, dx, dy).rgb;
    return texel;
}

struct Surface {
    vec3 position;
    vec3 geometricNormal; // unit, facing the incoming ray
    vec3 normal;          // shading normal: normal map applied, faced toward the viewer
    SurfaceParams params; // the material with the textured base colour
};

vec2 interpolatedUv(uvec4 tri, vec2 b) {
    return (1.0 - b.x - b.y) * vertices[tri.x].uv.xy + b.x * vertices[tri.y].uv.xy + b.y * vertices[tri.z].uv.xy;
}

// uv where another ray meets the hit triangle's plane: the rasteriser's neighbouring-pixel uv, for the
// texture derivatives of a primary hit.
vec2 uvOnTrianglePlane(uvec4 tri, vec3 origin, vec3 direction) {
    vec3 p0 = vertices[tri.x].position.xyz;
    vec3 e1 = vertices[tri.y].position.xyz - p0, e2 = vertices[tri.z].position.xyz - p0;
    vec3 p = cross(direction, e2);
    float inv = 1.0 / dot(e1, p);
    vec3 s = origin - p0;
    return interpolatedUv(tri, vec2(dot(s, p) * inv, dot(direction, cross(s, e1)) * inv));
}

// duvdx, duvdy: the texture footprint (zero: level 0, what secondary rays read).
Surface surfaceAt(vec3 origin, vec3 direction, Hit hit, bool normalMaps, vec2 duvdx, vec2 duvdy) {
    uvec4 tri = triangles[hit.triangle];
    TraceVertex a = vertices[tri.x], b = vertices[tri.y], c = vertices[tri.z];
    vec3 w = vec3(1.0 - hit.barycentric.x - hit.barycentric.y, hit.barycentric);
    TraceMaterialGpu m = materials[tri.w];
    Surface s;
    s.position = origin + hit.t * direction;
    vec3 ng = normalize(cross(b.position.xyz - a.position.xyz, c.position.xyz - a.position.xyz));
    bool backFace = dot(ng, direction) > 0.0;
    s.geometricNormal = backFace ? -ng : ng;
    vec2 uv = w.x * a.uv.xy + w.y * b.uv.xy + w.z * c.uv.xy;
    Frame f = makeFrame(w.x * a.normal.xyz + w.y * b.normal.xyz + w.z * c.normal.xyz,
                        w.x * a.tangent + w.y * b.tangent + w.z * c.tangent);
    vec3 n = f.N;
    if (normalMaps && m.flags.w != 0) {
        vec3 tn = normalize(decodeTangentNormal(sampleNormalTexel(m.flags.y, uv, duvdx, duvdy), m.maps.x));
        n = normalize(f.T * tn.x + f.B * tn.y + f.N * tn.z);
    }
    bool doubleSided = (m.flags.x & WRINKLE_TRACE_DOUBLE_SIDED) != 0;
    s.normal = (doubleSided && backFace) ? -n : n; // material.glsl faceForward
    vec3 base = m.baseColor.rgb;
    if (m.flags.z != 0) base *= sampleBaseColor(m.flags.y, uv, duvdx, duvdy).rgb;
    s.params = SurfaceParams(base, m.surface.x, m.surface.y, m.surface.z, m.surface.w, 0.0);
    return s;
}

// The lights a point sees, shaded by brdf.glsl's shade(), plus `ambient` x albedo (the raster modes' ambient
// term for the ray tracer; none for the path tracer, whose environment is traced).
vec3 shadeLocal(Surface s, vec3 V, bool shadows, vec3 ambient) {
    vec3 colour = ambient * s.params.baseColor;
    for (int i = 0; i < trace.image.z; ++i) {
        vec3 toLight = trace.lightPosition[i].xyz - s.position;
        vec3 L = toLight / length(toLight);
        if (shadows) {
            vec3 origin = offsetRayOrigin(s.position, dot(L, s.geometricNormal) >= 0.0 ? s.geometricNormal
                                                                                      : -s.geometricNormal);
            if (occluded(origin, L, length(trace.lightPosition[i].xyz - origin))) continue;
        }
        colour += shade(s.normal, L, V, s.params, trace.lightRadiance[i].rgb, vec3(0.0));
    }
    return colour;
}

// Schlick's Fresnel at the shading normal: the weight of a mirror bounce (Cook-Torrance's F0 rule).
vec3 mirrorWeight(Surface s, vec3 V) {
    vec3 f0 = mix(vec3(WRINKLE_DIELECTRIC_F0), s.params.baseColor, s.params.metallic);
    return f0 + (1.0 - f0) * pow(1.0 - max(dot(s.normal, V), 0.0), 5.0);
}

#endif
