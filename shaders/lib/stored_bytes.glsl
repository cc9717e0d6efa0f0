// Debug views write exact bytes: on an _SRGB target the encode is undone first, so that a PNG pixel reads
// back as the value written.
#ifndef WRINKLE_STORED_BYTES_GLSL
#define WRINKLE_STORED_BYTES_GLSL

// Undo the _SRGB target's encoding, so that the stored byte is round(value * 255).
vec3 asStoredBytes(vec3 value) {
    vec3 v = clamp(value, 0.0, 1.0);
    return mix(v / 12.92, pow((v + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), v));
}

vec4 debugOutput(vec3 value) {
#ifdef LINEAR_TARGET
    return vec4(value, 1.0);
#else
    return vec4(asStoredBytes(value), 1.0);
#endif
}

#endif
