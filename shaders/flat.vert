// Mode `flat`: constant colour on the same geometry — the floor every other mode's cost is measured against.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/vertex_input.glsl"
#include "lib/uniforms.h"

void main() { gl_Position = object.modelViewProjection * vec4(inPosition, 1.0); }
