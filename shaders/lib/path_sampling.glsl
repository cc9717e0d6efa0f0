// Monte Carlo sampling for the path tracer (Kajiya 1986, "The Rendering Equation"): a deterministic random
// sequence per pixel and sample (a PCG hash, Jarzynski & Olano 2020), cosine-weighted hemisphere sampling for
// the diffuse lobe and the specular lobe's own half-vector distribution (GGX for Cook-Torrance, Walter et al.
// 2007; (n+1)/(2 pi) cos^n for Blinn-Phong), mixed into one pdf so that either lobe may produce any direction.
#ifndef WRINKLE_PATH_SAMPLING_GLSL
#define WRINKLE_PATH_SAMPLING_GLSL

#include "brdf.glsl"

uint pcgHash(uint v) {
    uint state = v * 747796405u + 2891336453u;
    uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

// One stream per (pixel, sample): the same numbers on every run, whatever else was drawn before.
uint seedFor(uint pixel, uint sampleIndex, uint seed) {
#ifdef VARIANT_FROZEN_SEQUENCE // the wrong way: one sequence per pixel, repeated by every sample
    sampleIndex = 0u;
#endif
    return pcgHash(pixel ^ pcgHash(sampleIndex ^ pcgHash(seed + 0x9e3779b9u)));
}

float nextRandom(inout uint state) {
    state = pcgHash(state);
    return float(state >> 8) * (1.0 / 16777216.0);
}

// An orthonormal basis around n (Duff et al. 2017).
mat3 basisAround(vec3 n) {
    float s = n.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (s + n.z);
    float b = n.x * n.y * a;
    return mat3(vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x), vec3(b, s + n.y * n.y * a, -n.y), n);
}

// The half-vector lobe of the chosen BRDF: cos(theta_h) for a uniform u, and its density over H.
float sampleHalfCos(SurfaceParams s, float u) {
#ifdef BRDF_COOK_TORRANCE
    float a = s.roughness * s.roughness;
    return sqrt((1.0 - u) / (1.0 + (a * a - 1.0) * u));
#else
    return pow(u, 1.0 / (s.shininess + 1.0));
#endif
}

float halfVectorPdf(SurfaceParams s, float NdotH) {
#ifdef BRDF_COOK_TORRANCE
    float a = s.roughness * s.roughness;
    float a2 = a * a;
    float d = NdotH * NdotH * (a2 - 1.0) + 1.0;
    return a2 / (WRINKLE_PI * d * d) * NdotH;
#else
    return (s.shininess + 1.0) / (2.0 * WRINKLE_PI) * pow(NdotH, s.shininess);
#endif
}

// How often the specular lobe is sampled: never where it is zero (a Blinn-Phong surface without specular
// stays exactly Lambertian, as the white furnace needs).
float specularProbability(SurfaceParams s) {
#ifdef BRDF_COOK_TORRANCE
    return mix(0.25, 0.9, s.metallic);
#else
    if (s.specular <= 0.0) return 0.0;
    float diffuse = dot(s.baseColor, vec3(0.2126, 0.7152, 0.0722));
    return clamp(s.specular / (s.specular + diffuse), 0.1, 0.9);
#endif
}

// The mixture's density of direction L.
float directionPdf(vec3 N, vec3 L, vec3 V, SurfaceParams s) {
    float NdotL = dot(N, L);
    if (NdotL <= 0.0) return 0.0;
    float ps = specularProbability(s);
    float pdf = (1.0 - ps) * NdotL / WRINKLE_PI;
    if (ps > 0.0) {
        vec3 H = normalize(L + V);
        float VdotH = max(dot(V, H), 1e-6);
        pdf += ps * halfVectorPdf(s, max(dot(N, H), 0.0)) / (4.0 * VdotH);
    }
    return pdf;
}

// A direction from the mixture (it may point below the surface: the caller ends the path there).
vec3 sampleDirection(vec3 N, vec3 V, SurfaceParams s, inout uint rng) {
    float choose = nextRandom(rng), u1 = nextRandom(rng), u2 = nextRandom(rng);
    mat3 frame = basisAround(N);
    float phi = 2.0 * WRINKLE_PI * u2;
    if (choose >= specularProbability(s)) { // diffuse: cosine-weighted
        float r = sqrt(u1);
        return frame * vec3(r * cos(phi), r * sin(phi), sqrt(max(1.0 - u1, 0.0)));
    }
    float c = sampleHalfCos(s, u1);
    float sn = sqrt(max(1.0 - c * c, 0.0));
    vec3 H = frame * vec3(sn * cos(phi), sn * sin(phi), c);
    return reflect(-V, H);
}

#endif
