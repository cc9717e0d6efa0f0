// The two local illumination models of slide "Illumination models": Blinn-Phong and Cook-Torrance.
// The same formulas, term for term, as src/core/brdf.cpp (the CPU oracle); N, L, V are unit vectors.
#ifndef WRINKLE_BRDF_GLSL
#define WRINKLE_BRDF_GLSL

#include "shading_constants.h"

struct SurfaceParams {
    vec3 baseColor;  // linear albedo
    float metallic;
    float roughness;
    float specular;  // Blinn-Phong specular weight
    float shininess; // Blinn-Phong exponent
    float normalSpread; // alpha^2 a pixel's spread of normals adds to the lobe (lib/specular_aa.glsl); 0: none
};

// Energy-normalised Blinn-Phong: Lambert diffuse plus (n+8)/(8 pi) (N.H)^n.
vec3 blinnPhong(vec3 N, vec3 L, vec3 V, SurfaceParams s, vec3 radiance, vec3 ambient) {
    float NdotL = max(dot(N, L), 0.0);
    vec3 H = normalize(L + V);
    float NdotH = max(dot(N, H), 0.0);
    float normalisation = (s.shininess + 8.0) / (8.0 * WRINKLE_PI);
    vec3 diffuse = s.baseColor / WRINKLE_PI;
    float spec = s.specular * normalisation * pow(NdotH, s.shininess);
    return ambient * s.baseColor + radiance * NdotL * (diffuse + vec3(spec));
}

// Cook-Torrance: GGX distribution, Smith-Schlick geometry (k = (r+1)^2/8), Schlick Fresnel.
vec3 cookTorrance(vec3 N, vec3 L, vec3 V, SurfaceParams s, vec3 radiance, vec3 ambient) {
    float NdotL = max(dot(N, L), 0.0);
    float NdotV = max(dot(N, V), 0.0);
    vec3 H = normalize(L + V);
    float NdotH = max(dot(N, H), 0.0);
    float VdotH = max(dot(V, H), 0.0);

    float a = s.roughness * s.roughness;
    float a2 = a * a;
    float d = NdotH * NdotH * (a2 - 1.0) + 1.0;
    float D = a2 / (WRINKLE_PI * d * d);
    float k = (s.roughness + 1.0) * (s.roughness + 1.0) / 8.0;
    float G = (NdotL / (NdotL * (1.0 - k) + k)) * (NdotV / (NdotV * (1.0 - k) + k));
    vec3 F0 = mix(vec3(WRINKLE_DIELECTRIC_F0), s.baseColor, s.metallic);
    vec3 F = F0 + (1.0 - F0) * pow(1.0 - VdotH, 5.0);

    vec3 spec = D * G * F / max(4.0 * NdotL * NdotV, WRINKLE_CT_EPSILON);
    vec3 kd = (1.0 - F) * (1.0 - s.metallic);
    return ambient * s.baseColor + radiance * NdotL * (kd * s.baseColor / WRINKLE_PI + spec);
}

// The BRDF is chosen per pipeline by a define (BRDF_COOK_TORRANCE), not per pixel.
vec3 shade(vec3 N, vec3 L, vec3 V, SurfaceParams s, vec3 radiance, vec3 ambient) {
#ifdef BRDF_COOK_TORRANCE
    return cookTorrance(N, L, V, s, radiance, ambient);
#else
    return blinnPhong(N, L, V, s, radiance, ambient);
#endif
}

#endif
