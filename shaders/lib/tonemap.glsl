// Exposure and tone mapping (src/core/tonemap.h is the CPU half, with the references): the lit colour times
// 2^EV, then Khronos PBR Neutral or ACES (Hill's fit) when the pipeline defines TONEMAP_KHR_PBR_NEUTRAL or
// TONEMAP_ACES, before the target's sRGB encode. Debug views and `flat` are never tone mapped.
#ifndef WRINKLE_TONEMAP_GLSL
#define WRINKLE_TONEMAP_GLSL

#include "uniforms.h"

vec3 toneMapKhrPbrNeutral(vec3 color) {
    const float startCompression = 0.8 - 0.04;
    const float desaturation = 0.15;
    float x = min(color.r, min(color.g, color.b));
    float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    color -= offset;
    float peak = max(color.r, max(color.g, color.b));
    if (peak < startCompression) return color;
    const float d = 1.0 - startCompression;
    float newPeak = 1.0 - d * d / (peak + d - startCompression);
    color *= newPeak / peak;
    float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
    return mix(color, vec3(newPeak), g);
}

vec3 toneMapAces(vec3 color) {
    const mat3 acesInput = mat3(0.59719, 0.07600, 0.02840, 0.35458, 0.90834, 0.13383, 0.04823, 0.01566, 0.83777);
    const mat3 acesOutput =
        mat3(1.60475, -0.10208, -0.00327, -0.53108, 1.10813, -0.07276, -0.07367, -0.00605, 1.07602);
    vec3 v = acesInput * color;
    vec3 a = v * (v + 0.0245786) - 0.000090537;
    vec3 b = v * (0.983729 * v + 0.4329510) + 0.238081;
    return clamp(acesOutput * (a / b), 0.0, 1.0);
}

vec3 displayColor(vec3 linear) {
    vec3 c = linear * object.display.x;
#if defined(TONEMAP_KHR_PBR_NEUTRAL)
    c = toneMapKhrPbrNeutral(c);
#elif defined(TONEMAP_ACES)
    c = toneMapAces(c);
#endif
    return c;
}

#endif
