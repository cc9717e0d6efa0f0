// Slide "Normal Mapping in object/tangent space": uncompress a normal-map texel, n = c * 2 - 1, with glTF's
// normal scale on x and y; green is +Y (OpenGL / glTF convention). Shared by the raster modes
// (material.glsl sampleTangentNormal) and the ray tracers (trace_surface.glsl), whatever reads the texel.
#ifndef WRINKLE_TANGENT_NORMAL_GLSL
#define WRINKLE_TANGENT_NORMAL_GLSL

vec3 decodeTangentNormal(vec3 texel, float normalScale) {
    vec3 n = texel * 2.0 - 1.0;
#ifdef VARIANT_FLIP_GREEN // the wrong way: a DirectX (green-down) map read as if it were OpenGL
    n.y = -n.y;
#endif
    return n * vec3(normalScale, normalScale, 1.0);
}

#endif
