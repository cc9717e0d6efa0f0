// Slide "Bump Mapping" (Blinn 1978, per pixel in model space): the vertex stage hands the fragment stage
// L, V (not normalised) and the surface frame Pu = T, Pv = B, N.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/textured_vertex.glsl"

void main() { emitObjectSpaceVertex(); }
