// The per-vertex tangent frame (DESIGN.md "Per-vertex frame"): T orthonormalised against N, and the
// bitangent rebuilt as cross(N, T) * w, the glTF convention (w = tangent.w, the handedness).
#ifndef WRINKLE_FRAME_GLSL
#define WRINKLE_FRAME_GLSL

struct Frame {
    vec3 T;
    vec3 B;
    vec3 N;
};

Frame makeFrame(vec3 normal, vec4 tangent) {
    Frame f;
    f.N = normalize(normal);
    f.T = normalize(tangent.xyz - f.N * dot(f.N, tangent.xyz));
#ifdef VARIANT_IGNORE_HANDEDNESS // the wrong way: mirrored UV islands get their bitangent backwards
    f.B = cross(f.N, f.T);
#else
    f.B = cross(f.N, f.T) * (tangent.w < 0.0 ? -1.0 : 1.0);
#endif
    return f;
}

// Per-vertex L and V, unnormalised as the slides demand; the named wrong way normalises them here.
vec3 perVertexVector(vec3 v) {
#ifdef VARIANT_NORMALIZE_PER_VERTEX
    return normalize(v);
#else
    return v;
#endif
}

// Per-fragment normalisation of an interpolated vector ("Normalize all interpolated vectors !!!").
vec3 perFragmentNormalize(vec3 v) {
#ifdef VARIANT_NO_FRAGMENT_NORMALIZE
    return v;
#else
    return normalize(v);
#endif
}

#endif
