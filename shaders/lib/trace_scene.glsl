// The ray tracers' scene on the GPU (src/core/trace_scene.h, bvh.h, std430) and its traversal: a stack walk
// of the CPU-built SAH BVH with Moeller-Trumbore triangle tests (float; the CPU reference uses double).
// lavapipe has no ray-tracing extensions, so this is plain compute.
#ifndef WRINKLE_TRACE_SCENE_GLSL
#define WRINKLE_TRACE_SCENE_GLSL

#include "trace_abi.h"

struct BvhNode {
    vec3 lo;
    int first; // leaf: first triangle; inner: the left child (the right one follows it)
    vec3 hi;
    int count; // > 0: a leaf of `count` triangles
};
struct TraceVertex {
    vec4 position;
    vec4 normal;
    vec4 tangent; // xyz: T, w: handedness
    vec4 uv;
};
struct TraceMaterialGpu {
    vec4 baseColor; // rgb: linear factor; a: alpha factor
    vec4 surface;   // x: metallic, y: roughness, z: Blinn-Phong specular, w: shininess
    vec4 maps;      // x: normal scale
    ivec4 flags;    // x: WRINKLE_TRACE_* bits; y: texture slot; z: has a base-colour texture; w: has a normal map
};

layout(std430, set = 0, binding = 1) readonly buffer Nodes { BvhNode nodes[]; };
layout(std430, set = 0, binding = 2) readonly buffer Vertices { TraceVertex vertices[]; };
layout(std430, set = 0, binding = 3) readonly buffer Triangles { uvec4 triangles[]; }; // xyz: vertices, w: material
layout(std430, set = 0, binding = 4) readonly buffer Materials { TraceMaterialGpu materials[]; };

struct Hit {
    float t;
    int triangle;
    vec2 barycentric; // of vertices 1 and 2
};

// Moeller-Trumbore. cullBack: back faces of single-sided materials are not hit (the rasteriser culls them);
// shadow rays see both sides (a quad lit from the front shadows what lies behind it).
bool intersectTriangle(int index, vec3 origin, vec3 direction, float tMin, float tMax, bool cullBack, out Hit hit) {
    uvec4 tri = triangles[index];
    vec3 p0 = vertices[tri.x].position.xyz;
    vec3 e1 = vertices[tri.y].position.xyz - p0;
    vec3 e2 = vertices[tri.z].position.xyz - p0;
    vec3 p = cross(direction, e2);
    float det = dot(e1, p); // -dot(direction, N): < 0 is a back face
    cullBack = cullBack && (materials[tri.w].flags.x & WRINKLE_TRACE_DOUBLE_SIDED) == 0;
    if (det == 0.0 || (cullBack && det < 0.0)) return false;
    float inv = 1.0 / det;
    vec3 s = origin - p0;
    float b1 = dot(s, p) * inv;
    if (b1 < 0.0 || b1 > 1.0) return false;
    vec3 q = cross(s, e1);
    float b2 = dot(direction, q) * inv;
    if (b2 < 0.0 || b1 + b2 > 1.0) return false;
    float t = dot(e2, q) * inv;
    if (t <= tMin || t >= tMax) return false;
    hit = Hit(t, index, vec2(b1, b2));
    return true;
}

bool hitsBox(int node, vec3 origin, vec3 inverse, float tMin, float tMax) {
    vec3 t0 = (nodes[node].lo - origin) * inverse, t1 = (nodes[node].hi - origin) * inverse;
    vec3 lo = min(t0, t1), hi = max(t0, t1);
    return max(max(lo.x, lo.y), max(lo.z, tMin)) <= min(min(hi.x, hi.y), min(hi.z, tMax));
}

// The closest hit in (tMin, tMax); anyHitOnly: stop at the first, either side (shadow rays).
bool traceClosest(vec3 origin, vec3 direction, float tMin, float tMax, bool anyHitOnly, out Hit best) {
    best = Hit(tMax, -1, vec2(0.0));
    if (trace.image.w == 0) return false;
    vec3 inverse = 1.0 / direction;
    int stack[WRINKLE_BVH_STACK + 1];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        int node = stack[--top];
        if (!hitsBox(node, origin, inverse, tMin, best.t)) continue;
        if (nodes[node].count > 0) {
            for (int i = 0; i < nodes[node].count; ++i) {
                Hit h;
                if (intersectTriangle(nodes[node].first + i, origin, direction, tMin, best.t, !anyHitOnly, h)) {
                    best = h;
                    if (anyHitOnly) return true;
                }
            }
        } else {
            stack[top++] = nodes[node].first + 1;
            stack[top++] = nodes[node].first;
        }
    }
    return best.triangle >= 0;
}

bool occluded(vec3 origin, vec3 direction, float tMax) {
    Hit h;
    return traceClosest(origin, direction, 0.0, tMax, true, h);
}

// core/ray_tracer.cpp offsetRayOrigin.
vec3 offsetRayOrigin(vec3 position, vec3 towardSide) {
    float scale = max(max(abs(position.x), abs(position.y)), abs(position.z)) + 1.0;
    return position + towardSide * float(WRINKLE_RAY_OFFSET) * scale;
}

#endif
