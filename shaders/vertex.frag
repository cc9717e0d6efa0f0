// Slide "Simple model — per-vertex lighting": the interpolated colour is the result ("Fast but Inaccurate").
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/tonemap.glsl"

layout(location = 0) in vec3 inColor;
layout(location = 0) out vec4 outColor;

void main() { outColor = vec4(displayColor(inColor), 1.0); } // exposure and tone map per fragment
