// Slide "Simple model — per-vertex lighting": vectors in model space, normalised per vertex, the local
// illumination model evaluated per vertex, stored as a colour and interpolated across the primitive.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/vertex_input.glsl"
#include "lib/object.glsl"
#include "lib/lights.glsl"

layout(location = 0) out vec3 outColor;

void main() {
    vec3 N = normalize(inNormal);
    vec3 V = normalize(object.eyePosition.xyz - inPosition);
    // Every light per vertex, its fall-off and cone included: the slide's "fast but inaccurate".
    SurfaceParams s = objectSurface();
    s.baseColor *= vertexColor().rgb; // COLOR_0 (white without it)
    vec3 colour = object.ambient.rgb * s.baseColor;
    for (int i = 0; i < WRINKLE_LIGHT_COUNT; ++i)
        colour += shade(N, normalize(modelToLight(i, inPosition)), V, s, lightRadianceAt(i, inPosition), vec3(0.0));
    colour += object.emission.rgb; // the factor: no textures per vertex
    outColor = (int(object.maps.w) & WRINKLE_FLAG_UNLIT) != 0 ? s.baseColor : colour;
    passVertexExtras();
    gl_Position = object.modelViewProjection * vec4(inPosition, 1.0);
}
