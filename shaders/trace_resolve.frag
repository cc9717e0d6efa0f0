// The ray tracers' output pass: the traced (or accumulated) linear radiance of this pixel, divided by the
// samples summed, written to the render target — the same sRGB encode and readback as every raster mode.
#version 460
layout(std430, set = 0, binding = 0) readonly buffer Radiance { vec4 radiance[]; };
layout(push_constant) uniform Resolve {
    int width;
    float scale; // 1 / samples accumulated
} resolve;
layout(location = 0) out vec4 outColor;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 sum = radiance[pixel.y * resolve.width + pixel.x];
    outColor = vec4(sum.rgb * resolve.scale, 1.0);
}
