// The debug views: the tangent frame and the texture inputs, shown as colours.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/textured_vertex.glsl"

void main() { emitObjectSpaceVertex(); }
