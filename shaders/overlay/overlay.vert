#version 450
// The viewer's on-screen UI (issue 18): Dear ImGui's triangles, positioned in framebuffer pixels. ImGui
// picks its colours as sRGB values; the swapchain is an _SRGB format that encodes on write, so the vertex
// colours are decoded to linear here and the window shows the colours ImGui meant.
layout(push_constant) uniform Placement {
    vec2 scale;     // 2 / display size
    vec2 translate; // -1 - origin * scale
} placement;

layout(location = 0) in vec2 inPosition;
layout(location = 1) in vec2 inUv;
layout(location = 2) in vec4 inColor; // R8G8B8A8_UNORM: sRGB-encoded values

layout(location = 0) out vec2 outUv;
layout(location = 1) out vec4 outColor;

vec3 srgbToLinear(vec3 c) {
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

void main() {
    outUv = inUv;
    outColor = vec4(srgbToLinear(inColor.rgb), inColor.a);
    gl_Position = vec4(inPosition * placement.scale + placement.translate, 0.0, 1.0);
}
