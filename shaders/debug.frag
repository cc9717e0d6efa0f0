// The debug views (one define each): vectors v in [-1,1] shown as v * 0.5 + 0.5, stored as those exact
// byte values (the sRGB target's encode is undone first), so a PNG pixel reads back as the vector.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/object.glsl"
#include "lib/frame.glsl"
#include "lib/material.glsl"
#include "lib/textured_fragment.glsl"
#include "lib/stored_bytes.glsl"

void main() {
    vec3 value = vec3(0.0);
#if defined(DEBUG_NORMAL)
    value = perFragmentNormalize(inNormal) * 0.5 + 0.5; // variant no-fragment-normalize: shown unnormalised
#elif defined(DEBUG_TANGENT)
    value = perFragmentNormalize(inTangent) * 0.5 + 0.5;
#elif defined(DEBUG_BITANGENT)
    value = perFragmentNormalize(inBitangent) * 0.5 + 0.5;
#elif defined(DEBUG_HANDEDNESS)
    value = inHandedness < 0.0 ? vec3(1.0, 0.15, 0.1) : vec3(0.1, 0.8, 0.2); // red: mirrored (w = -1)
#elif defined(DEBUG_UV)
    value = vec3(fract(inUv), 0.0);
#elif defined(DEBUG_NORMALMAP_TEXEL)
    value = texture(normalMap, inUv).rgb; // the raw texel, before the TBN (srgb-normalmap: decoded as colour)
#elif defined(DEBUG_HEIGHT)
    value = vec3(texture(heightMap, inUv).r);
#endif
    outColor = debugOutput(value);
}
