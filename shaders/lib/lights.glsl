// KHR_lights_punctual in the shaders (the CPU half is src/core/punctual_light.h): point, spot and directional
// lights with the spec's range window and spot cone, and the lecture's CLI light (no fall-off). Every lit mode
// sums WRINKLE_LIGHT_COUNT lights (a define per pipeline: a one-light scene pays for one). Each mode moves L per
// light as its slide says (per vertex, unnormalised, in model or tangent space); the fall-off and the cone are
// evaluated per fragment from the interpolated model-space position, which is exact (positions interpolate
// linearly) and independent of the space L was moved to. `vertex` evaluates everything per vertex.
#ifndef WRINKLE_LIGHTS_GLSL
#define WRINKLE_LIGHTS_GLSL

#include "uniforms.h"
#include "brdf.glsl"
#include "frame.glsl"

#ifndef WRINKLE_LIGHT_COUNT
#define WRINKLE_LIGHT_COUNT 1
#endif

int lightType(int i) { return int(object.lightRadiances[i].w); }

// The lecture's L = light - vertex in model space, unnormalised; a directional light's is its direction.
vec3 modelToLight(int i, vec3 modelPosition) {
    vec3 p = object.lightPositions[i].xyz;
    return lightType(i) == WRINKLE_LIGHT_DIRECTIONAL ? p : p - modelPosition;
}

// The radiance light i delivers at a model-space point: colour x intensity, times (point and spot)
// clamp(1 - (d / range)^4, 0, 1) / d^2 with d in world units, times (spot) the squared linear cone ramp.
vec3 lightRadianceAt(int i, vec3 modelPosition) {
    vec4 radiance = object.lightRadiances[i];
    int type = lightType(i);
    if (type == WRINKLE_LIGHT_DIRECTIONAL || type == WRINKLE_LIGHT_LECTURE) return radiance.rgb;
    vec3 toLight = (object.lightPositions[i].xyz - modelPosition) * object.display.y;
    float d2 = max(dot(toLight, toLight), 1e-12);
    float attenuation = 1.0 / d2;
    float range = object.lightSpots[i].w;
    if (range > 0.0) {
        float r2 = d2 / (range * range);
        attenuation *= clamp(1.0 - r2 * r2, 0.0, 1.0);
    }
    if (type == WRINKLE_LIGHT_SPOT) {
        float cd = dot(object.lightSpots[i].xyz, -toLight * inversesqrt(d2));
        float t = clamp(cd * object.lightCones[i].x + object.lightCones[i].y, 0.0, 1.0);
        attenuation *= t * t;
    }
    return radiance.rgb * attenuation;
}

// Every light's BRDF with its own interpolated L (normalised here, per fragment); no ambient.
vec3 sumLights(vec3 N, vec3 V, SurfaceParams s, vec3 modelPosition, vec3 toLight[WRINKLE_LIGHT_COUNT]) {
    vec3 colour = vec3(0.0);
    for (int i = 0; i < WRINKLE_LIGHT_COUNT; ++i)
        colour += shade(N, perFragmentNormalize(toLight[i]), V, s, lightRadianceAt(i, modelPosition), vec3(0.0));
    return colour;
}

// Ambient once, then the lights.
vec3 shadeLights(vec3 N, vec3 V, SurfaceParams s, vec3 modelPosition, vec3 toLight[WRINKLE_LIGHT_COUNT]) {
    return object.ambient.rgb * s.baseColor + sumLights(N, V, s, modelPosition, toLight);
}

#endif
