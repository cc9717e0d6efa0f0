// Mode `flat`: constant colour on the same geometry — the floor every other mode's cost is measured against.
// The colour travels as a flat varying: on lavapipe a uniform-buffer read per fragment measured dearer than
// the interpolated colour of `vertex`, which made the floor higher than a lit mode.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "lib/vertex_input.glsl"
#include "lib/uniforms.h"

layout(location = 0) flat out vec3 outColor;

void main() {
    gl_Position = object.modelViewProjection * vec4(inPosition, 1.0);
    outColor = object.flatColor.rgb;
    passVertexExtras(); // nothing reads them here; written so that every vertex stage's outputs are defined
}
