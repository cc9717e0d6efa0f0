// The fragment-stage inputs matching lib/textured_vertex.glsl.
#ifndef WRINKLE_TEXTURED_FRAGMENT_GLSL
#define WRINKLE_TEXTURED_FRAGMENT_GLSL

#include "lights.glsl"

layout(location = 0) in vec3 inPosition; // model space
layout(location = 1) in vec3 inToEye;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec3 inTangent;
layout(location = 4) in vec3 inBitangent;
layout(location = 5) in vec3 inNormal;
layout(location = 6) in float inHandedness;
layout(location = 7) in vec3 inToLight[WRINKLE_LIGHT_COUNT]; // model space, one per light
layout(location = 0) out vec4 outColor;

#endif
