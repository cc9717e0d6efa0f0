// Mode `flat`: constant colour, no lighting.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/uniforms.h"

layout(location = 0) out vec4 outColor;

void main() { outColor = vec4(object.flatColor.rgb, 1.0); }
