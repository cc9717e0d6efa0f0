// Slide "Illumination models" (global: ray tracing), Whitted 1980: a primary ray per pixel centre, a hard
// shadow ray toward each light, mirror bounces weighted by Fresnel up to trace.options.x deep; every hit
// shaded by the raster modes' own code (trace_surface.glsl). The CPU reference is src/core/ray_tracer.cpp.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/trace_surface.glsl"

layout(local_size_x = WRINKLE_TRACE_GROUP, local_size_y = WRINKLE_TRACE_GROUP) in;
layout(std430, set = 0, binding = 6) buffer Radiance { vec4 radiance[]; }; // linear rgb, a: coverage

// The variants that switch a part off (modes.cpp): the CPU reference's TraceOptions.
#ifdef VARIANT_NO_SHADOWS
const bool shadows = false;
#else
const bool shadows = true;
#endif
#ifdef VARIANT_IGNORE_NORMALMAP
const bool normalMaps = false;
#else
const bool normalMaps = true;
#endif

// camera.h pixelRay: the ray through a pixel centre, unprojected from the near and far planes.
vec3 pixelDirection(vec2 pixel) {
    vec2 ndc = pixel / vec2(trace.image.xy) * 2.0 - 1.0;
    vec4 nearPoint = trace.inverseViewProjection * vec4(ndc, 0.0, 1.0);
    vec4 farPoint = trace.inverseViewProjection * vec4(ndc, 1.0, 1.0);
    return normalize(farPoint.xyz / farPoint.w - nearPoint.xyz / nearPoint.w);
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, trace.image.xy))) return;
    vec3 origin = trace.eye.xyz;
    vec3 direction = pixelDirection(vec2(pixel) + 0.5);
    vec3 colour = vec3(0.0), weight = vec3(1.0);
    float coverage = 0.0;
    for (int depth = 0;; ++depth) {
        Hit hit;
        if (!traceClosest(origin, direction, 0.0, 1e30, false, hit)) {
            colour += weight * trace.background.rgb;
            break;
        }
        vec2 dx = vec2(0.0), dy = vec2(0.0);
        if (depth == 0) { // the rasteriser's texture footprint: uv at the neighbouring pixels' rays
            coverage = 1.0;
            uvec4 tri = triangles[hit.triangle];
            vec2 uv = interpolatedUv(tri, hit.barycentric);
            dx = uvOnTrianglePlane(tri, origin, pixelDirection(vec2(pixel) + vec2(1.5, 0.5))) - uv;
            dy = uvOnTrianglePlane(tri, origin, pixelDirection(vec2(pixel) + vec2(0.5, 1.5))) - uv;
        }
        Surface s = surfaceAt(origin, direction, hit, normalMaps, dx, dy);
        vec3 V = -direction;
        colour += weight * shadeLocal(s, V, shadows, trace.ambient.rgb);
        if (depth >= trace.options.x) break;
        weight *= mirrorWeight(s, V);
        vec3 r = reflect(direction, s.normal);
        origin = offsetRayOrigin(s.position, dot(r, s.geometricNormal) >= 0.0 ? s.geometricNormal : -s.geometricNormal);
        direction = r;
    }
    radiance[pixel.y * trace.image.x + pixel.x] = vec4(colour, coverage);
}
