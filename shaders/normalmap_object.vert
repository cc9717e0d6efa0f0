// Slide "Normal Mapping in object space" (per vertex): L, V (not normalised), and the UVW-to-object-space
// matrix's T, B, N vectors (slide "UVW to Object Space Matrix"), all interpolated across the primitive.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/textured_vertex.glsl"

void main() { emitObjectSpaceVertex(); }
