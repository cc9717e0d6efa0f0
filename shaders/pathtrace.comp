// Slide "Illumination models" (global): path tracing (Kajiya 1986) on the raster modes' normals and BRDFs.
// Per sample: a primary ray through a jittered point of the pixel; at every hit next-event estimation toward
// each point light (a shadow ray; point lights cannot be hit by chance), then a direction drawn from the
// BRDF's own lobes (path_sampling.glsl) and weighted by shade()/pdf — the material code of the raster modes,
// evaluated with unit radiance; Russian roulette after three bounces. Escaping rays see the uniform
// environment trace.ambient (what the raster modes' ambient term approximates); primary misses see the
// background. The sum over samples goes into the radiance buffer: at once, or added frame by frame.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/trace_surface.glsl"
#include "lib/path_sampling.glsl"

layout(local_size_x = WRINKLE_TRACE_GROUP, local_size_y = WRINKLE_TRACE_GROUP) in;
layout(std430, set = 0, binding = 6) buffer Radiance { vec4 radiance[]; }; // linear rgb summed over samples

const int kMaxDepth = 64;      // a cap Russian roulette makes practically unreachable
const int kRouletteDepth = 3;  // bounces before Russian roulette may end a path

vec3 pixelDirection(vec2 pixel) {
    vec2 ndc = pixel / vec2(trace.image.xy) * 2.0 - 1.0;
    vec4 nearPoint = trace.inverseViewProjection * vec4(ndc, 0.0, 1.0);
    vec4 farPoint = trace.inverseViewProjection * vec4(ndc, 1.0, 1.0);
    return normalize(farPoint.xyz / farPoint.w - nearPoint.xyz / nearPoint.w);
}

vec3 tracePath(ivec2 pixel, inout uint rng) {
    vec2 jitter = vec2(nextRandom(rng), nextRandom(rng));
    vec3 origin = trace.eye.xyz;
    vec3 direction = pixelDirection(vec2(pixel) + jitter);
    vec3 colour = vec3(0.0), throughput = vec3(1.0);
    for (int depth = 0; depth < kMaxDepth; ++depth) {
        Hit hit;
        if (!traceClosest(origin, direction, 0.0, 1e30, false, hit)) {
            colour += throughput * (depth == 0 ? trace.background.rgb : trace.ambient.rgb);
            break;
        }
        Surface s = surfaceAt(origin, direction, hit, true, vec2(0.0), vec2(0.0));
        vec3 V = -direction;
#ifdef VARIANT_AMBIENT_TWICE // the wrong way: the raster modes' ambient term on top of the environment it stands for
        colour += throughput * shadeLocal(s, V, true, trace.ambient.rgb);
#else
        colour += throughput * shadeLocal(s, V, true, vec3(0.0));
#endif
        vec3 L = sampleDirection(s.normal, V, s.params, rng);
        float pdf = directionPdf(s.normal, L, V, s.params);
        if (pdf <= 0.0) break;
        throughput *= shade(s.normal, L, V, s.params, vec3(1.0), vec3(0.0)) / pdf;
        if (depth + 1 >= kRouletteDepth) {
            float survive = min(max(throughput.r, max(throughput.g, throughput.b)), 0.95);
            if (nextRandom(rng) >= survive) break;
            throughput /= survive;
        }
        // An interpolated or bumped normal may send L under the facet: it leaves from the side it heads to.
        origin = offsetRayOrigin(s.position, dot(L, s.geometricNormal) >= 0.0 ? s.geometricNormal : -s.geometricNormal);
        direction = L;
    }
    return colour;
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, trace.image.xy))) return;
    uint index = uint(pixel.y * trace.image.x + pixel.x);
    vec3 sum = samples.first == 0 ? vec3(0.0) : radiance[index].rgb;
    for (int i = 0; i < samples.count; ++i) {
        uint rng = seedFor(index, uint(samples.first + i), uint(trace.sampling.x));
        sum += tracePath(pixel, rng);
    }
    radiance[index] = vec4(sum, 1.0);
}
